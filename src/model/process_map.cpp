#include "model/process_map.hpp"

#include <signal.h>
#include <sys/mman.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <cstdint>
#include <cstring>
#include <exception>
#include <new>

#include "model/parallel.hpp"

namespace gts {

namespace {

std::atomic<bool> g_allowed{false};
bool g_in_child = false;

// The children of the process_map calls under way, for signal_process_tasks (0: a free slot).
constexpr std::size_t kMaxChildren = 64;
std::atomic<pid_t> g_children[kMaxChildren];
static_assert(std::atomic<pid_t>::is_always_lock_free, "read in a signal handler");

void register_child(pid_t pid) {
  for (auto& c : g_children) {
    pid_t free = 0;
    if (c.compare_exchange_strong(free, pid)) return;
  }
}
void unregister_child(pid_t pid) {
  for (auto& c : g_children) {
    pid_t mine = pid;
    if (c.compare_exchange_strong(mine, 0)) return;
  }
}

// What the processes of one process_map share, in an anonymous shared mapping: the index
// counter, and the number of its processes that have run out of tasks (their cores idle,
// which the tasks still running may claim for their parallel_for calls).
struct Shared {
  std::atomic<std::uint64_t> next{0};
  std::atomic<int> idle{0};
};
static_assert(std::atomic<std::uint64_t>::is_always_lock_free &&
                  std::atomic<int>::is_always_lock_free,
              "lock-free atomics work across processes");

class SharedState {
 public:
  SharedState() {
    void* p =
        mmap(nullptr, sizeof(Shared), PROT_READ | PROT_WRITE, MAP_SHARED | MAP_ANONYMOUS, -1, 0);
    if (p != MAP_FAILED) shared_ = new (p) Shared();
  }
  ~SharedState() {
    if (shared_) munmap(shared_, sizeof(Shared));
  }
  SharedState(const SharedState&) = delete;
  SharedState& operator=(const SharedState&) = delete;
  bool ok() const { return shared_ != nullptr; }
  std::uint64_t next() { return shared_->next.fetch_add(1); }
  Shared* get() { return shared_; }

 private:
  Shared* shared_ = nullptr;
};

// The process_map whose tasks this thread runs (the parent's calling thread, or a child's one
// thread), null elsewhere: where idle cores may be claimed.
thread_local Shared* t_tasks = nullptr;

// Marks the thread as running tasks of `s` for its lifetime; at the end this process's core is
// idle.
class TaskScope {
 public:
  explicit TaskScope(Shared* s) : s_(s) { t_tasks = s; }
  ~TaskScope() {
    t_tasks = nullptr;
    s_->idle.fetch_add(1);
  }
  TaskScope(const TaskScope&) = delete;
  TaskScope& operator=(const TaskScope&) = delete;

 private:
  Shared* s_;
};

bool write_all(int fd, const void* data, std::size_t len) {
  const char* p = static_cast<const char*>(data);
  while (len > 0) {
    const ssize_t w = write(fd, p, len);
    if (w < 0 && errno == EINTR) continue;
    if (w <= 0) return false;
    p += w;
    len -= std::size_t(w);
  }
  return true;
}

// Reads exactly len bytes; false at end of file or on an error.
bool read_all(int fd, void* data, std::size_t len) {
  char* p = static_cast<char*>(data);
  while (len > 0) {
    const ssize_t r = read(fd, p, len);
    if (r < 0 && errno == EINTR) continue;
    if (r <= 0) return false;
    p += r;
    len -= std::size_t(r);
  }
  return true;
}

// One result on the pipe: index, length, bytes (a task that threw is not reported).
struct RecordHead {
  std::uint64_t index;
  std::uint64_t length;
};

[[noreturn]] void child_main(std::size_t n, const std::function<std::string(std::size_t)>& task,
                             SharedState& shared, int fd) {
  g_in_child = true;
  for (auto& c : g_children) c.store(0);  // the parent's, not this process's
  prctl(PR_SET_PDEATHSIG, SIGKILL);       // no orphan if the parent dies
  {
    TaskScope scope(shared.get());
    for (std::uint64_t i = shared.next(); i < n; i = shared.next()) {
      std::string out;
      try {
        out = task(std::size_t(i));
      } catch (...) {
        continue;  // run again by the parent, where the exception is thrown again
      }
      const RecordHead h{i, out.size()};
      if (!write_all(fd, &h, sizeof h) || !write_all(fd, out.data(), out.size())) break;
    }
  }
  close(fd);
  _exit(0);
}

struct Child {
  pid_t pid;
  int fd;  // read end of its pipe
};

}  // namespace

void allow_process_tasks(bool allowed) { g_allowed.store(allowed); }
bool process_tasks_allowed() { return g_allowed.load(); }
bool in_process_task() { return g_in_child; }

int claim_idle_process_cores(int wanted) {
  Shared* s = t_tasks;
  if (!s || wanted <= 0) return 0;
  int idle = s->idle.load();
  while (idle > 0) {
    const int take = std::min(idle, wanted);
    if (s->idle.compare_exchange_weak(idle, idle - take)) return take;
  }
  return 0;
}

void release_idle_process_cores(int n) {
  if (t_tasks && n > 0) t_tasks->idle.fetch_add(n);
}

bool in_process_map_tasks() { return t_tasks != nullptr; }

void signal_process_tasks(int sig) noexcept {
  for (auto& c : g_children) {
    const pid_t pid = c.load();
    if (pid > 0) kill(pid, sig);
  }
}

std::optional<std::vector<std::string>> process_map(
    std::size_t n, const std::function<std::string(std::size_t)>& task, int processes) {
  if (!g_allowed.load() || g_in_child || processes < 2 || n < 2 || in_parallel_region())
    return std::nullopt;
  SharedState shared;
  if (!shared.ok()) return std::nullopt;
  const std::size_t nchild = std::min({std::size_t(processes), n, kMaxChildren + 1}) - 1;
  std::vector<Child> children;
  for (std::size_t c = 0; c < nchild; ++c) {
    int fds[2];
    if (pipe(fds) != 0) break;
    const pid_t pid = fork();
    if (pid < 0) {
      close(fds[0]);
      close(fds[1]);
      break;
    }
    if (pid == 0) {
      close(fds[0]);
      for (const Child& ch : children) close(ch.fd);
      child_main(n, task, shared, fds[1]);
    }
    close(fds[1]);
    register_child(pid);
    children.push_back({pid, fds[0]});
  }
  if (children.empty()) return std::nullopt;
  std::vector<std::string> out(n);
  std::vector<char> have(n, 0);
  std::vector<std::exception_ptr> error(n);
  {
    TaskScope scope(shared.get());
    for (std::uint64_t i = shared.next(); i < n; i = shared.next()) {
      try {
        out[i] = task(std::size_t(i));
        have[i] = 1;
      } catch (...) {
        error[i] = std::current_exception();
      }
    }
  }
  for (const Child& ch : children) {
    RecordHead h{};
    while (read_all(ch.fd, &h, sizeof h)) {
      if (h.index >= n) break;
      std::string s(std::size_t(h.length), '\0');
      if (!read_all(ch.fd, s.data(), s.size())) break;
      out[h.index] = std::move(s);
      have[h.index] = 1;
    }
    close(ch.fd);
    int status = 0;
    while (waitpid(ch.pid, &status, 0) < 0 && errno == EINTR) {
    }
    unregister_child(ch.pid);
  }
  // What the children did not report, here, in index order (a serial loop's exception).
  for (std::size_t i = 0; i < n; ++i) {
    if (have[i]) continue;
    if (error[i]) std::rethrow_exception(error[i]);
    out[i] = task(i);
  }
  return out;
}

}  // namespace gts
