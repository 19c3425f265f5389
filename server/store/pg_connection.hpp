#pragma once

#include <condition_variable>
#include <cstdint>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

struct pg_conn;
struct pg_result;

namespace gridsweep::server {

/// The rows of one libpq statement; values are text, as sent by the server.
class PgRows {
 public:
  explicit PgRows(pg_result* result);
  int size() const;
  std::string text(int row, int column) const;
  std::int64_t integer(int row, int column) const;
  bool is_null(int row, int column) const;
  /// Rows an INSERT, UPDATE or DELETE touched.
  int affected() const;

 private:
  std::shared_ptr<pg_result> result_;
};

/// One libpq connection (libpq's C API: a connection is used by one thread
/// at a time, which PgPool ensures).
class PgConnection {
 public:
  /// Connects or throws std::runtime_error; the password is passed apart
  /// from the URI so that neither error texts nor logs can carry it.
  PgConnection(const std::string& uri, const std::string& password);
  ~PgConnection();
  PgConnection(const PgConnection&) = delete;
  PgConnection& operator=(const PgConnection&) = delete;

  /// Runs one statement with text parameters ($1, $2, ...); throws
  /// std::runtime_error with the server's message on failure.
  PgRows exec(const char* sql, const std::vector<std::string>& params = {});
  /// Connected and outside any transaction: fit to hand to the next user.
  bool reusable() const;

 private:
  pg_conn* conn_ = nullptr;
};

/// A few connections shared by the HTTP and worker threads. A connection
/// that broke, or was returned inside a transaction, is dropped, and the
/// next acquire opens a fresh one: that is how the service recovers from a
/// database restart without being told.
class PgPool {
 public:
  PgPool(std::string uri, std::string password, int size);

  class Lease {
   public:
    Lease(PgPool& pool, std::unique_ptr<PgConnection> connection);
    ~Lease();
    Lease(const Lease&) = delete;
    Lease& operator=(const Lease&) = delete;
    PgConnection* operator->() { return connection_.get(); }
    PgConnection& operator*() { return *connection_; }

   private:
    PgPool& pool_;
    std::unique_ptr<PgConnection> connection_;
  };

  /// Waits for a free connection, opening one when fewer than `size` are
  /// open; throws when the database cannot be reached.
  Lease acquire();

 private:
  void give_back(std::unique_ptr<PgConnection> connection);

  const std::string uri_;
  const std::string password_;
  const int size_;
  std::mutex mutex_;
  std::condition_variable returned_;
  std::vector<std::unique_ptr<PgConnection>> idle_;
  int open_ = 0;
};

/// Runs `body` inside BEGIN ... COMMIT on one connection; an exception
/// rolls back (or drops the connection) and propagates.
template <typename Body>
auto in_transaction(PgConnection& connection, Body&& body) {
  connection.exec("BEGIN");
  try {
    if constexpr (std::is_void_v<decltype(body())>) {
      body();
      connection.exec("COMMIT");
    } else {
      auto value = body();
      connection.exec("COMMIT");
      return value;
    }
  } catch (...) {
    try {
      connection.exec("ROLLBACK");
    } catch (...) {  // NOLINT(bugprone-empty-catch): the first error is the one to report
    }
    throw;
  }
}

/// The URI with any password (user:password@ or password=) replaced by
/// "***", for logs.
std::string redact_uri(const std::string& uri);

}  // namespace gridsweep::server
