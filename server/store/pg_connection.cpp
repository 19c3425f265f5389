#include "server/store/pg_connection.hpp"

#include "server/store/plan_store.hpp"

#include <libpq-fe.h>

#include <regex>
#include <stdexcept>

namespace gridsweep::server {

PgRows::PgRows(pg_result* result) : result_(result, PQclear) {}

int PgRows::size() const { return PQntuples(result_.get()); }

std::string PgRows::text(int row, int column) const {
  return {PQgetvalue(result_.get(), row, column),
          static_cast<std::size_t>(PQgetlength(result_.get(), row, column))};
}

std::int64_t PgRows::integer(int row, int column) const {
  if (is_null(row, column)) return 0;
  return std::stoll(PQgetvalue(result_.get(), row, column));
}

bool PgRows::is_null(int row, int column) const { return PQgetisnull(result_.get(), row, column) != 0; }

int PgRows::affected() const {
  const char* count = PQcmdTuples(result_.get());
  return count == nullptr || *count == '\0' ? 0 : std::stoi(count);
}

PgConnection::PgConnection(const std::string& uri, const std::string& password) {
  // The URI is expanded first, so the keywords after it win over what it
  // says; connect_timeout bounds how long an unreachable server stalls.
  // client_min_messages: the server's notices ("already exists,
  // skipping") are not for the service's log.
  std::vector<const char*> keywords = {"dbname", "connect_timeout", "application_name", "client_encoding",
                                       "options"};
  std::vector<const char*> values = {uri.c_str(), "3", "gridsweep", "UTF8", "-c client_min_messages=warning"};
  if (!password.empty()) {
    keywords.push_back("password");
    values.push_back(password.c_str());
  }
  keywords.push_back(nullptr);
  values.push_back(nullptr);
  conn_ = PQconnectdbParams(keywords.data(), values.data(), 1);
  if (conn_ == nullptr) throw std::runtime_error("plan store: out of memory connecting to PostgreSQL");
  if (PQstatus(conn_) != CONNECTION_OK) {
    std::string message = PQerrorMessage(conn_);
    PQfinish(conn_);
    conn_ = nullptr;
    while (!message.empty() && (message.back() == '\n' || message.back() == ' ')) message.pop_back();
    throw StoreUnreachable("plan store: cannot connect to PostgreSQL: " + message);
  }
}

PgConnection::~PgConnection() {
  if (conn_ != nullptr) PQfinish(conn_);
}

PgRows PgConnection::exec(const char* sql, const std::vector<std::string>& params) {
  std::vector<const char*> values;
  values.reserve(params.size());
  for (const auto& param : params) values.push_back(param.c_str());
  // Without parameters, PQexec: it also runs a script of several
  // statements, as a migration step is.
  PGresult* result = values.empty() ? PQexec(conn_, sql)
                                    : PQexecParams(conn_, sql, static_cast<int>(values.size()), nullptr,
                                                   values.data(), nullptr, nullptr, 0);
  PgRows rows(result);
  const ExecStatusType status = PQresultStatus(result);
  if (status != PGRES_COMMAND_OK && status != PGRES_TUPLES_OK) {
    std::string message = PQerrorMessage(conn_);
    while (!message.empty() && (message.back() == '\n' || message.back() == ' ')) message.pop_back();
    if (PQstatus(conn_) == CONNECTION_BAD) throw StoreUnreachable("plan store: " + message);
    throw std::runtime_error("plan store: " + message);
  }
  return rows;
}

bool PgConnection::reusable() const {
  return PQstatus(conn_) == CONNECTION_OK && PQtransactionStatus(conn_) == PQTRANS_IDLE;
}

PgPool::PgPool(std::string uri, std::string password, int size)
    : uri_(std::move(uri)), password_(std::move(password)), size_(size) {}

PgPool::Lease::Lease(PgPool& pool, std::unique_ptr<PgConnection> connection)
    : pool_(pool), connection_(std::move(connection)) {}

PgPool::Lease::~Lease() { pool_.give_back(std::move(connection_)); }

PgPool::Lease PgPool::acquire() {
  std::unique_lock lock(mutex_);
  returned_.wait(lock, [this] { return !idle_.empty() || open_ < size_; });
  if (!idle_.empty()) {
    auto connection = std::move(idle_.back());
    idle_.pop_back();
    return Lease(*this, std::move(connection));
  }
  ++open_;
  lock.unlock();
  try {
    return Lease(*this, std::make_unique<PgConnection>(uri_, password_));
  } catch (...) {
    lock.lock();
    --open_;
    returned_.notify_one();
    throw;
  }
}

void PgPool::give_back(std::unique_ptr<PgConnection> connection) {
  std::lock_guard lock(mutex_);
  if (connection && connection->reusable()) {
    idle_.push_back(std::move(connection));
  } else {
    // When one connection broke, the idle ones most likely broke with it
    // (a database restart): dropping them spares the next users a failure each.
    open_ -= 1 + static_cast<int>(idle_.size());
    idle_.clear();
  }
  returned_.notify_all();
}

std::string redact_uri(const std::string& uri) {
  static const std::regex kUserinfoPassword(R"(^([a-z]+://[^:/@?]*):[^@/?]*@)", std::regex::icase);
  static const std::regex kQueryPassword(R"(([?&]password=)[^&]*)", std::regex::icase);
  std::string redacted = std::regex_replace(uri, kUserinfoPassword, "$1:***@");
  return std::regex_replace(redacted, kQueryPassword, "$1***");
}

}  // namespace gridsweep::server
