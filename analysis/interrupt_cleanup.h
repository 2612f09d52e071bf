#pragma once
// What an interrupted command leaves: nothing. The staging folders and partial
// files a command registers here are removed when SIGINT or SIGTERM arrives,
// and the process exits with 128 + the signal (130, 143). The signals are
// taken by a thread of their own that waits for them (sigwait), so no work
// thread is interrupted and the removal runs outside a signal handler.

#include <filesystem>

namespace elevsim {

// call once, first thing in main, before any thread starts: blocks SIGINT and
// SIGTERM in this thread (and so in every thread started after it) and starts
// the thread that waits for them
void install_interrupt_cleanup();

// a path to remove (folder or file) if the process is interrupted; the guard
// holds the registry while a staging folder is renamed into place, so that an
// interrupt sees it either staged or committed
void register_for_cleanup(const std::filesystem::path& path);
void unregister_for_cleanup(const std::filesystem::path& path);

// register_for_cleanup for the guard's lifetime: unregistered however the scope ends
class CleanupRegistration {
 public:
  explicit CleanupRegistration(std::filesystem::path path) : path_(std::move(path)) { register_for_cleanup(path_); }
  ~CleanupRegistration() { unregister_for_cleanup(path_); }
  CleanupRegistration(const CleanupRegistration&) = delete;
  CleanupRegistration& operator=(const CleanupRegistration&) = delete;

 private:
  std::filesystem::path path_;
};

class CleanupLock {
 public:
  CleanupLock();
  ~CleanupLock();
  CleanupLock(const CleanupLock&) = delete;
  CleanupLock& operator=(const CleanupLock&) = delete;
};

}  // namespace elevsim
