#pragma once

#include <string>

namespace gridsweep::server::testing {

/// A PostgreSQL server of this test process's own: Debian's initdb and
/// pg_ctl (/usr/lib/postgresql/15/bin) in a temporary directory, on a free
/// loopback port, run as `nobody` when the test runs as root (PostgreSQL
/// refuses root). Password authentication (scram) is on, so connecting
/// proves the password reached the client. Stopped and removed at exit.
class PostgresInstance {
 public:
  /// The process's instance, started on first use; nullptr when the
  /// binaries are absent or it cannot start, with the reason in
  /// skip_reason().
  static PostgresInstance* get();
  static const std::string& skip_reason();

  PostgresInstance(const PostgresInstance&) = delete;
  PostgresInstance& operator=(const PostgresInstance&) = delete;
  ~PostgresInstance();

  /// A fresh empty database; its URI (no password in it).
  std::string create_database();
  std::string uri(const std::string& database) const;
  const std::string& password() const { return password_; }
  /// pg_ctl stop (fast) and start again, for outage tests.
  bool stop();
  bool start();

 private:
  PostgresInstance() = default;
  bool init(std::string& why);
  int run(const std::string& command) const;

  std::string dir_;
  std::string bin_;
  std::string as_user_;  ///< "runuser -u nobody -- " when root, else empty
  std::string password_ = "s3cret-for-tests";
  int port_ = 0;
  int databases_ = 0;
  bool running_ = false;
};

}  // namespace gridsweep::server::testing
