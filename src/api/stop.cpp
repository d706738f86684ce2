// api's StopBridge (internal.hpp): a caller's stop flag -> the library's stop signal.
#include <chrono>
#include <csignal>

#include "arisim/sim/simulation.hpp"
#include "internal.hpp"

namespace arisim::api {

StopBridge::StopBridge(const std::atomic<bool>* stop) : stop_(stop) {
  if (!stop_) return;
  watcher_ = std::thread([this] {
    while (!done_.load()) {
      if (stop_->load()) {
        if (g_stop_signal.load() == 0) {
          g_stop_signal.store(SIGINT);
          raised_ = true;
        }
        return;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
  });
}

StopBridge::~StopBridge() {
  done_ = true;
  if (watcher_.joinable()) watcher_.join();
  if (raised_.load()) g_stop_signal.store(0);
}

}  // namespace arisim::api
