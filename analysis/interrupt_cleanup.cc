#include "analysis/interrupt_cleanup.h"

#include <pthread.h>
#include <unistd.h>

#include <csignal>
#include <mutex>
#include <set>
#include <thread>

namespace elevsim {

namespace fs = std::filesystem;

namespace {

std::recursive_mutex& registry_mutex() {
  static std::recursive_mutex m;
  return m;
}
std::set<fs::path>& registry() {
  static std::set<fs::path> r;
  return r;
}

sigset_t interrupt_signals() {
  sigset_t s;
  sigemptyset(&s);
  sigaddset(&s, SIGINT);
  sigaddset(&s, SIGTERM);
  return s;
}

}  // namespace

void install_interrupt_cleanup() {
  static std::once_flag once;
  std::call_once(once, [] {
    const sigset_t s = interrupt_signals();
    pthread_sigmask(SIG_BLOCK, &s, nullptr);
    std::thread([s] {
      int sig = 0;
      while (sigwait(&s, &sig) != 0) {
      }
      {
        std::lock_guard lock(registry_mutex());
        for (const auto& p : registry()) {
          std::error_code ec;
          fs::remove_all(p, ec);
        }
      }
      ::_exit(128 + sig);
    }).detach();
  });
}

void register_for_cleanup(const fs::path& path) {
  std::lock_guard lock(registry_mutex());
  registry().insert(path);
}

void unregister_for_cleanup(const fs::path& path) {
  std::lock_guard lock(registry_mutex());
  registry().erase(path);
}

CleanupLock::CleanupLock() { registry_mutex().lock(); }
CleanupLock::~CleanupLock() { registry_mutex().unlock(); }

}  // namespace elevsim
