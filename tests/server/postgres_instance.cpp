#include "postgres_instance.hpp"

#include <fmt/format.h>
#include <pwd.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <random>

#include "server/store/pg_connection.hpp"
#include "support.hpp"

namespace gridsweep::server::testing {
namespace {

constexpr const char* kBin = "/usr/lib/postgresql/15/bin";

std::string& reason() {
  static std::string text;
  return text;
}

}  // namespace

PostgresInstance* PostgresInstance::get() {
  // Built once, torn down at exit: every test of the process shares the
  // server and gets databases of its own.
  static std::unique_ptr<PostgresInstance> instance = []() -> std::unique_ptr<PostgresInstance> {
    std::unique_ptr<PostgresInstance> made(new PostgresInstance());
    std::string why;
    if (!made->init(why)) {
      reason() = why;
      return nullptr;
    }
    return made;
  }();
  return instance.get();
}

const std::string& PostgresInstance::skip_reason() { return reason(); }

int PostgresInstance::run(const std::string& command) const {
  return std::system((as_user_ + command + " >>" + dir_ + "/commands.log 2>&1").c_str());
}

bool PostgresInstance::init(std::string& why) {
  namespace fs = std::filesystem;
  bin_ = kBin;
  if (!fs::exists(bin_ + "/initdb") || !fs::exists(bin_ + "/pg_ctl")) {
    why = fmt::format("PostgreSQL is not installed ({}/initdb missing): scripts/setup.sh installs it", bin_);
    return false;
  }
  std::random_device random;
  dir_ = (fs::temp_directory_path() / fmt::format("gridsweep-pg-{:08x}", random())).string();
  fs::create_directories(dir_);
  if (geteuid() == 0) {
    const passwd* nobody = getpwnam("nobody");
    if (nobody == nullptr || std::system("command -v runuser >/dev/null") != 0) {
      why = "running as root, and there is no user 'nobody' or no runuser to start PostgreSQL as";
      return false;
    }
    if (chown(dir_.c_str(), nobody->pw_uid, nobody->pw_gid) != 0) {
      why = "cannot hand " + dir_ + " to the user nobody";
      return false;
    }
    as_user_ = "runuser -u nobody -- ";
  }
  {
    std::ofstream pw(dir_ + "/pwfile");
    pw << password_ << "\n";
  }
  fs::permissions(dir_ + "/pwfile", fs::perms::owner_read | fs::perms::group_read | fs::perms::others_read);
  if (run(fmt::format("{}/initdb -D {}/data -U gridsweep --pwfile={}/pwfile --auth=scram-sha-256 -E UTF8"
                      " --locale=C --no-sync",
                      bin_, dir_, dir_)) != 0) {
    why = "initdb failed; see " + dir_ + "/commands.log";
    return false;
  }
  port_ = free_port();
  if (!start()) {
    why = "pg_ctl start failed; see " + dir_ + "/commands.log and " + dir_ + "/server.log";
    return false;
  }
  return true;
}

bool PostgresInstance::start() {
  // fsync off: the tests kill replicas, never the machine.
  running_ = run(fmt::format("{}/pg_ctl -D {}/data -l {}/server.log -w -t 60 -o \"-p {} -k {}"
                             " -c listen_addresses=127.0.0.1 -c fsync=off -c max_connections=200\" start",
                             bin_, dir_, dir_, port_, dir_)) == 0;
  return running_;
}

bool PostgresInstance::stop() {
  const bool stopped = run(fmt::format("{}/pg_ctl -D {}/data -w -t 60 -m fast stop", bin_, dir_)) == 0;
  running_ = !stopped;
  return stopped;
}

PostgresInstance::~PostgresInstance() {
  if (running_) run(fmt::format("{}/pg_ctl -D {}/data -w -t 30 -m immediate stop", bin_, dir_));
  std::error_code ec;
  std::filesystem::remove_all(dir_, ec);
}

std::string PostgresInstance::uri(const std::string& database) const {
  return fmt::format("postgresql://gridsweep@127.0.0.1:{}/{}", port_, database);
}

std::string PostgresInstance::create_database() {
  const std::string name = fmt::format("test_{}_{}", static_cast<long>(getpid()), ++databases_);
  PgConnection admin(uri("postgres"), password_);
  admin.exec(("CREATE DATABASE " + name).c_str());
  return uri(name);
}

}  // namespace gridsweep::server::testing
