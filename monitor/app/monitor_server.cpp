#include "monitor_server.hpp"

#include <httplib.h>

#include <chrono>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "satyrr/monitor/snapshot_json.hpp"
#include "satyrr/monitor/sse.hpp"

namespace satyrr::monitor {
namespace {

std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in)
    throw std::runtime_error("cannot read " + path +
                             " (Debian package libjs-dygraphs; http.dygraphs_dir)");
  std::ostringstream os;
  os << in.rdbuf();
  return os.str();
}

}  // namespace

MonitorServer::MonitorServer(const HttpConfig& cfg, SnapshotFn snapshot)
    : cfg_(cfg),
      snapshot_(std::move(snapshot)),
      dygraph_js_(read_file(cfg.dygraphs_dir + "/dygraph.min.js")),
      dygraph_css_(read_file(cfg.dygraphs_dir + "/dygraph.min.css")),
      server_(std::make_unique<httplib::Server>()) {
  auto& s = *server_;
  s.Get("/", [](const httplib::Request&, httplib::Response& res) {
    res.set_content(kMonitorPage, "text/html; charset=utf-8");
  });
  s.Get("/dygraph.min.js", [this](const httplib::Request&, httplib::Response& res) {
    res.set_content(dygraph_js_, "application/javascript");
  });
  s.Get("/dygraph.min.css", [this](const httplib::Request&, httplib::Response& res) {
    res.set_content(dygraph_css_, "text/css");
  });
  s.Get("/snapshot.json", [this](const httplib::Request&, httplib::Response& res) {
    res.set_header("Cache-Control", "no-store");
    res.set_content(to_json(snapshot_()), "application/json");
  });
  s.Get("/events", [this](const httplib::Request&, httplib::Response& res) {
    res.set_header("Cache-Control", "no-store");
    const auto period = std::chrono::duration<double>(1.0 / cfg_.push_rate_hz);
    auto next = std::chrono::steady_clock::now();
    res.set_chunked_content_provider(
        "text/event-stream", [this, period, next](std::size_t, httplib::DataSink& sink) mutable {
          if (stopping_.load()) return false;
          next += std::chrono::duration_cast<std::chrono::steady_clock::duration>(period);
          std::this_thread::sleep_until(next);
          if (stopping_.load()) return false;
          const std::string ev = sse_event("snapshot", to_json(snapshot_()));
          return sink.write(ev.data(), ev.size());
        });
  });
}

MonitorServer::~MonitorServer() { stop(); }

bool MonitorServer::bind() { return server_->bind_to_port(cfg_.address.c_str(), cfg_.port); }

void MonitorServer::serve() { server_->listen_after_bind(); }

void MonitorServer::stop() {
  stopping_.store(true);
  if (server_) server_->stop();
}

std::string MonitorServer::url() const {
  return "http://" + cfg_.address + ":" + std::to_string(cfg_.port) + "/";
}

}  // namespace satyrr::monitor
