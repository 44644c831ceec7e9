// The live view's server: bad ports are refused naming --view, the counters follow publish(),
// the page carries the counter the browser test reads, and a view that ends at once stops and
// frees its port.
#include "mapcomm/view/LiveView.hpp"  // first: httplib.h brings <resolv.h>, whose _res macro breaks Eigen

#include <gtest/gtest.h>
#include <httplib.h>

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "TinyScenario.hpp"

namespace mapcomm::view {
namespace {

class LiveViewTest : public ::testing::Test {
 protected:
  void SetUp() override {
    folder_ = std::filesystem::temp_directory_path() / ("mapcomm-liveview-" + std::to_string(::getpid()));
    loaded_ = std::make_unique<io::LoadedScenario>(io::loadScenario(testing::writeTinyScenario(folder_)));
  }
  void TearDown() override { std::filesystem::remove_all(folder_); }

  // A port nobody listens on: the kernel's pick for a socket closed again at once.
  static int freePort() {
    const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
    sockaddr_in address{};
    address.sin_family = AF_INET;
    address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    EXPECT_EQ(::bind(fd, reinterpret_cast<sockaddr*>(&address), sizeof address), 0);
    socklen_t length = sizeof address;
    ::getsockname(fd, reinterpret_cast<sockaddr*>(&address), &length);
    ::close(fd);
    return ntohs(address.sin_port);
  }
  // Whether a server could listen on 127.0.0.1:port now (bound as the view binds, SO_REUSEADDR).
  static bool canListenOn(int port) {
    const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
    const int yes = 1;
    ::setsockopt(fd, SOL_SOCKET, SO_REUSEADDR, &yes, sizeof yes);
    sockaddr_in address{};
    address.sin_family = AF_INET;
    address.sin_port = htons(static_cast<std::uint16_t>(port));
    address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    const bool free = ::bind(fd, reinterpret_cast<sockaddr*>(&address), sizeof address) == 0 && ::listen(fd, 1) == 0;
    ::close(fd);
    return free;
  }
  static nlohmann::json status(int port) {
    httplib::Client client("127.0.0.1", port);
    const auto response = client.Get("/status.json");
    EXPECT_TRUE(response) << "no answer on port " << port;
    return response ? nlohmann::json::parse(response->body) : nlohmann::json{};
  }

  std::filesystem::path folder_;
  std::unique_ptr<io::LoadedScenario> loaded_;
};

TEST_F(LiveViewTest, PortsOutOfRangeAreRefusedNamingTheFlag) {
  for (int port : {0, -1, 65536}) {
    try {
      LiveView view(port, *loaded_, Framework::Uninformed, 1);
      FAIL() << "port " << port << " was accepted";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("--view"), std::string::npos) << e.what();
    }
    EXPECT_THROW(checkViewPortAvailable(port), std::invalid_argument);
  }
}

TEST_F(LiveViewTest, ABusyPortIsRefusedNamingTheFlag) {
  const int port = freePort();
  LiveView first(port, *loaded_, Framework::Uninformed, 1);
  EXPECT_THROW(checkViewPortAvailable(port), std::invalid_argument);
  try {
    LiveView view(port, *loaded_, Framework::Uninformed, 1);
    FAIL() << "a second server on port " << port << " was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("--view " + std::to_string(port)), std::string::npos) << e.what();
  }
}

TEST_F(LiveViewTest, StatusFollowsThePublishedSteps) {
  const int port = freePort();
  LiveView view(port, *loaded_, Framework::Uninformed, 1);
  EXPECT_EQ(status(port).at("step"), 0);
  ActorAgent actor(loaded_->scenario, loaded_->map, {}, Framework::Uninformed, 1);
  for (int i = 0; i < 3; ++i) {
    const PlanPacket plan = actor.beginStep();
    const StepRecord record = actor.endStep();
    view.publish(actor, plan, record);
  }
  // The picture is redrawn at most kMaxRendersPerSecond times a second: wait for the next one.
  nlohmann::json s;
  for (int attempt = 0; attempt < 50; ++attempt) {
    s = status(port);
    if (s.at("step") == 3) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  EXPECT_EQ(s.at("step"), 3);
  EXPECT_EQ(s.at("actor"), nlohmann::json({actor.position().row, actor.position().col}));
  EXPECT_EQ(s.at("bits"), 0);
  EXPECT_TRUE(s.at("sensor").is_null()) << "no Sensor in U";

  httplib::Client client("127.0.0.1", port);
  const auto page = client.Get("/");
  ASSERT_TRUE(page);
  EXPECT_NE(page->body.find("id=\"step\""), std::string::npos);
  const auto png = client.Get("/map.png");
  ASSERT_TRUE(png);
  EXPECT_EQ(png->get_header_value("Content-Type"), "image/png");
  EXPECT_EQ(png->body.substr(1, 3), "PNG");
}

TEST_F(LiveViewTest, AViewThatEndsAtOnceStopsAndFreesItsPort) {
  for (int i = 0; i < 20; ++i) {
    SCOPED_TRACE("view " + std::to_string(i));
    const int port = freePort();
    {
      LiveView view(port, *loaded_, Framework::Uninformed, 1);
      EXPECT_FALSE(canListenOn(port)) << "the view does not hold its port (the check below would prove nothing)";
    }
    EXPECT_TRUE(canListenOn(port)) << "port " << port << " is still held after the view was destroyed";
  }
}

}  // namespace
}  // namespace mapcomm::view
