// Issue 8: each known weakness of cpp-httplib 0.11.4 attacked on loopback.
#include <gtest/gtest.h>
#include <spdlog/sinks/ostream_sink.h>
#include <spdlog/spdlog.h>
#include <sys/socket.h>
#include <unistd.h>

#include <fstream>
#include <sstream>

#include "support.hpp"

namespace gridsweep::server::testing {
namespace {

using nlohmann::json;

int count_responses(const std::string& reply) {
  int count = 0;
  for (std::size_t at = reply.find("HTTP/1.1 "); at != std::string::npos;
       at = reply.find("HTTP/1.1 ", at + 1))
    ++count;
  return count;
}

int status_of(const std::string& reply) {
  if (reply.rfind("HTTP/1.1 ", 0) != 0 || reply.size() < 12) return -1;
  return std::stoi(reply.substr(9, 3));
}

const std::string kSmuggled = "GET /healthz HTTP/1.1\r\nHost: x\r\n\r\n";

class Hardening : public ::testing::Test {
 protected:
  Hardening() : server_(test_config(dir_.path())) {}
  std::string exchange(const std::string& bytes) { return raw_exchange(server_.port(), bytes); }
  TempDir dir_;
  TestServer server_;
};

TEST_F(Hardening, ChunkedBodiesNeedALength) {
  const std::string reply = exchange(
      "POST /v1/plans HTTP/1.1\r\nHost: x\r\nContent-Type: application/json\r\nTransfer-Encoding: "
      "chunked\r\n\r\n"
      "5\r\n{\"a\":\r\n0\r\n\r\n" +
      kSmuggled);
  EXPECT_EQ(status_of(reply), 411) << reply;
  EXPECT_EQ(count_responses(reply), 1) << "the rest of the connection is never parsed";
}

TEST_F(Hardening, NegativeChunkSizeDoesNotHang) {
  const std::string reply = exchange(
      "POST /v1/plans HTTP/1.1\r\nHost: x\r\nContent-Type: application/json\r\nTransfer-Encoding: "
      "chunked\r\n\r\n"
      "-5\r\nxxxxx\r\n");
  EXPECT_EQ(status_of(reply), 411) << reply;
}

TEST_F(Hardening, LengthAndTransferEncodingTogetherAre400) {
  const std::string reply = exchange(
      "POST /v1/plans HTTP/1.1\r\nHost: x\r\nContent-Type: application/json\r\nContent-Length: 5\r\n"
      "Transfer-Encoding: chunked\r\n\r\n0\r\n\r\n" +
      kSmuggled);
  EXPECT_EQ(status_of(reply), 400) << reply;
  EXPECT_EQ(count_responses(reply), 1);
}

TEST_F(Hardening, BodyWithoutLengthIs411) {
  const std::string reply =
      exchange("POST /v1/plans HTTP/1.1\r\nHost: x\r\nContent-Type: application/json\r\n\r\n{}");
  EXPECT_EQ(status_of(reply), 411) << reply;
}

TEST_F(Hardening, CompressedBodiesAre415AndNeverInflated) {
  const std::string body = "\x1f\x8b\x08\x00\x00\x00\x00\x00\x00\x03garbage" + kSmuggled;
  const std::string reply = exchange(
      "POST /v1/plans HTTP/1.1\r\nHost: x\r\nContent-Type: application/json\r\nContent-Encoding: gzip\r\n"
      "Content-Length: " +
      std::to_string(body.size()) + "\r\n\r\n" + body);
  EXPECT_EQ(status_of(reply), 415) << reply;
  EXPECT_EQ(count_responses(reply), 1) << "the unread body is never parsed as a request";
  const std::string brotli = exchange(
      "POST /v1/plans HTTP/1.1\r\nHost: x\r\nContent-Type: application/json\r\nContent-Encoding: br\r\n"
      "Content-Length: 2\r\n\r\n{}");
  EXPECT_EQ(status_of(brotli), 415) << brotli;
}

TEST_F(Hardening, RangeIsIgnoredEverywhere) {
  std::string ranges = "bytes=0-";
  for (int i = 0; i < 200; ++i) ranges += ",0-";
  auto client = server_.client();
  auto full = client.Get("/openapi.json");
  ASSERT_TRUE(full && full->status == 200);
  auto ranged = client.Get("/openapi.json", {{"Range", ranges}});
  ASSERT_TRUE(ranged);
  EXPECT_EQ(ranged->status, 200);
  EXPECT_EQ(ranged->body.size(), full->body.size()) << "no multiplied multipart answer";
  auto single = client.Get("/healthz", {{"Range", "bytes=0-1"}});
  ASSERT_TRUE(single);
  EXPECT_EQ(single->status, 200);
  EXPECT_EQ(json::parse(single->body)["status"], "ok");
}

TEST(HardeningWeb, RangeIsIgnoredOnStaticFiles) {
  TempDir dir;
  ServerConfig config = test_config(dir.path());
  std::filesystem::create_directories(config.web_dir);
  std::ofstream(config.web_dir + "/index.html") << std::string(3000, 'x');
  TestServer server(config);
  std::string ranges = "bytes=0-";
  for (int i = 0; i < 200; ++i) ranges += ",0-";
  auto answer = server.client().Get("/index.html", {{"Range", ranges}});
  ASSERT_TRUE(answer);
  EXPECT_EQ(answer->status, 200);
  EXPECT_EQ(answer->body.size(), 3000u);
}

TEST_F(Hardening, RequestIdIsValidatedNotEchoedRaw) {
  const std::string reply =
      exchange("GET /healthz HTTP/1.1\r\nHost: x\r\nX-Request-Id: abc%0D%0AInjected:%20yes\r\n\r\n");
  EXPECT_EQ(status_of(reply), 200) << reply;
  EXPECT_EQ(reply.find("Injected"), std::string::npos) << reply;
  EXPECT_NE(reply.find("X-Request-Id: "), std::string::npos);
  auto good = server_.client().Get("/healthz", {{"X-Request-Id", "fleet-7.run:42"}});
  ASSERT_TRUE(good);
  EXPECT_EQ(good->get_header_value("X-Request-Id"), "fleet-7.run:42");
  auto generated = server_.client().Get("/healthz");
  ASSERT_TRUE(generated);
  EXPECT_FALSE(generated->get_header_value("X-Request-Id").empty());
}

TEST_F(Hardening, LogsUseTheSocketPeerNotRemoteAddrHeaders) {
  std::ostringstream captured;
  auto sink = std::make_shared<spdlog::sinks::ostream_sink_mt>(captured);
  auto access = spdlog::get("access");
  ASSERT_TRUE(access);
  access->sinks().push_back(sink);
  const auto level = access->level();
  access->set_level(spdlog::level::info);
  const std::string reply = exchange(
      "GET /healthz HTTP/1.1\r\nHost: x\r\nREMOTE_ADDR: 6.6.6.6\r\nREMOTE_PORT: 1\r\nX-Request-Id: "
      "peer-test\r\n\r\n");
  access->flush();
  access->sinks().pop_back();
  access->set_level(level);
  EXPECT_EQ(status_of(reply), 200);
  const std::string log = captured.str();
  EXPECT_NE(log.find("peer-test"), std::string::npos) << log;
  EXPECT_NE(log.find("127.0.0.1"), std::string::npos) << log;
  EXPECT_EQ(log.find("6.6.6.6"), std::string::npos) << log;
}

TEST_F(Hardening, BodyOfABodylessMethodIsNotASecondRequest) {
  const std::string reply =
      exchange("GET /healthz HTTP/1.1\r\nHost: x\r\nContent-Length: " + std::to_string(kSmuggled.size()) +
               "\r\n\r\n" + kSmuggled);
  EXPECT_EQ(status_of(reply), 400) << reply;
  EXPECT_EQ(count_responses(reply), 1) << reply;
}

TEST_F(Hardening, OneRequestPerConnectionWithoutAProxy) {
  const std::string reply = exchange(kSmuggled + kSmuggled);
  EXPECT_EQ(count_responses(reply), 1) << reply;
  EXPECT_NE(reply.find("Connection: close"), std::string::npos);
}

TEST(HardeningProxy, KeepAliveBehindAProxyButEarlyRejectionsStillClose) {
  TempDir dir;
  ServerConfig config = test_config(dir.path());
  config.behind_proxy = true;
  TestServer server(config);
  // httplib 0.11.4 does not pipeline, so the second request waits for the
  // first answer, as a proxy's would.
  int fd = open_socket(server.port());
  ASSERT_GE(fd, 0);
  std::string replies;
  char buffer[4096];
  for (int i = 0; i < 2; ++i) {
    ::send(fd, kSmuggled.data(), kSmuggled.size(), MSG_NOSIGNAL);
    // Wait for this answer (sanitized builds are slow), up to 10 s.
    const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(10);
    while (count_responses(replies) < i + 1 && std::chrono::steady_clock::now() < until) {
      ssize_t got = ::recv(fd, buffer, sizeof buffer, MSG_DONTWAIT);
      if (got > 0) {
        replies.append(buffer, static_cast<std::size_t>(got));
      } else {
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
      }
    }
  }
  ::close(fd);
  EXPECT_EQ(count_responses(replies), 2) << replies;
  const std::string body = "xx" + kSmuggled;
  const std::string reply = raw_exchange(
      server.port(),
      "POST /v1/plans HTTP/1.1\r\nHost: x\r\nContent-Type: application/json\r\nContent-Encoding: gzip\r\n"
      "Content-Length: " +
          std::to_string(body.size()) + "\r\n\r\n" + body,
      std::chrono::milliseconds(3000));
  EXPECT_EQ(status_of(reply), 415) << reply;
  EXPECT_EQ(count_responses(reply), 1) << reply;
}

TEST_F(Hardening, DeepJsonIs400NotACrash) {
  const std::string deep = std::string(100'000, '[') + std::string(100'000, ']');
  auto answer = server_.client().Post("/v1/plans", deep, "application/json");
  ASSERT_TRUE(answer);
  EXPECT_EQ(answer->status, 400);
  EXPECT_EQ(json::parse(answer->body)["status"], 400);
  auto health = server_.client().Get("/healthz");
  ASSERT_TRUE(health);
  EXPECT_EQ(health->status, 200);
}

TEST(HardeningSockets, HealthAnswersWithIdleAndSlowlorisSocketsAndBusyWorkers) {
  TempDir dir;
  ServerConfig config = test_config(dir.path());
  config.workers = 1;
  const HeldPlanner held;
  TestServer server(config, held.planner());
  auto client = server.client();
  auto busy = client.Post("/v1/plans", {{"Prefer", "respond-async"}}, small_plan_body(), "application/json");
  ASSERT_TRUE(busy && busy->status == 202);
  ASSERT_TRUE(held.wait_started());
  std::vector<int> sockets;
  for (int i = 0; i < 32; ++i) sockets.push_back(open_socket(server.port()));
  std::vector<int> slow;
  for (int i = 0; i < 32; ++i) {
    int fd = open_socket(server.port());
    ::send(fd, "GET /healthz HTTP/1.1\r\nHo", 25, MSG_NOSIGNAL);
    slow.push_back(fd);
  }
  for (int round = 0; round < 3; ++round) {
    for (int fd : slow) ::send(fd, "s", 1, MSG_NOSIGNAL);
    auto health = server.client(10).Get("/healthz");
    ASSERT_TRUE(health) << "round " << round;
    EXPECT_EQ(health->status, 200);
  }
  for (int fd : sockets) ::close(fd);
  for (int fd : slow) ::close(fd);
}

}  // namespace
}  // namespace gridsweep::server::testing
