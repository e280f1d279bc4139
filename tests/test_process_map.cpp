// process_map (model/process_map.hpp): tasks in forked processes, results in index order, the
// serial loop's exception, children that fail or die, when it declines, signals; and Bytes, the
// results' encoding (model/bytes.hpp).
#include <signal.h>
#include <unistd.h>

#include <atomic>
#include <catch2/catch.hpp>
#include <chrono>
#include <cmath>
#include <cstring>
#include <limits>
#include <mutex>
#include <set>
#include <stdexcept>
#include <string>
#include <thread>

#include "model/bytes.hpp"
#include "model/parallel.hpp"
#include "model/process_map.hpp"

using namespace gts;

namespace {

// Allows process tasks for the scope of a test.
struct AllowProcesses {
  AllowProcesses() { allow_process_tasks(true); }
  ~AllowProcesses() { allow_process_tasks(false); }
};

// Index i's result: "i" and the process that computed it ("i@pid").
std::string index_and_pid(size_t i) {
  std::this_thread::sleep_for(std::chrono::milliseconds(10));  // both processes get some
  return std::to_string(i) + "@" + std::to_string(getpid());
}

std::string index_of(const std::string& s) { return s.substr(0, s.find('@')); }

}  // namespace

TEST_CASE("process_map declines unless allowed, for one process or task, inside parallel_for",
          "[parallel][process]") {
  const auto task = [](size_t i) { return std::to_string(i); };
  CHECK_FALSE(process_tasks_allowed());
  CHECK_FALSE(process_map(4, task, 2));
  AllowProcesses allow;
  CHECK_FALSE(process_map(4, task, 1));
  CHECK_FALSE(process_map(1, task, 2));
  bool inside = true;
  parallel_for(
      2,
      [&](size_t k) {
        if (k == 0) inside = !process_map(4, task, 2).has_value();
      },
      2);
  CHECK(inside);
  CHECK_FALSE(in_process_task());
}

TEST_CASE("process_map: every index once, in index order, on both processes",
          "[parallel][process]") {
  AllowProcesses allow;
  const auto out = process_map(12, index_and_pid, 2);
  REQUIRE(out);
  REQUIRE(out->size() == 12);
  std::set<std::string> pids;
  for (size_t i = 0; i < out->size(); ++i) {
    CHECK(index_of((*out)[i]) == std::to_string(i));
    pids.insert((*out)[i].substr((*out)[i].find('@') + 1));
  }
  CHECK(pids.size() == 2);
  CHECK(pids.count(std::to_string(getpid())) == 1);
  // Bytes come back as they were, zeros and high bytes included.
  const auto bytes = process_map(
      3, [](size_t i) { return std::string("\0\xff", 2) + std::string(i * 100000, char(i)); }, 2);
  REQUIRE(bytes);
  for (size_t i = 0; i < 3; ++i)
    CHECK((*bytes)[i] == std::string("\0\xff", 2) + std::string(i * 100000, char(i)));
}

TEST_CASE("process_map: a failing or dying child's tasks run here; the lowest index's exception",
          "[parallel][process]") {
  AllowProcesses allow;
  // In a child, index 2 throws and index 5 kills its process: both are run again here.
  const auto flaky = [](size_t i) {
    if (in_process_task() && i == 2) throw std::runtime_error("child only");
    if (in_process_task() && i == 5) _exit(3);
    return index_and_pid(i);
  };
  const auto out = process_map(8, flaky, 2);
  REQUIRE(out);
  for (size_t i = 0; i < 8; ++i) CHECK(index_of((*out)[i]) == std::to_string(i));
  // Indices 3 and 6 throw wherever they run: index 3's exception, as a serial loop's.
  const auto failing = [](size_t i) -> std::string {
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
    if (i == 3 || i == 6) throw std::runtime_error("task " + std::to_string(i));
    return std::to_string(i);
  };
  CHECK_THROWS_WITH(process_map(8, failing, 2), "task 3");
}

TEST_CASE("process_map: the last task claims the cores of the processes out of tasks",
          "[parallel][process]") {
  AllowProcesses allow;
  CHECK_FALSE(in_process_map_tasks());
  CHECK(claim_idle_process_cores(1) == 0);  // outside a map's tasks: none
  // In a child or on this process: there the task waits until the other process has run out
  // of tasks and its core can be claimed (at most 10 s), gives it back, then runs a
  // parallel_for of 2 sleeping tasks, which gets the idle core: 2 threads. The other
  // process's task takes 20 ms (so that each process takes one of the two).
  for (const bool in_child : {true, false}) {
    const auto out = process_map(
        2,
        [&](size_t) -> std::string {
          if (in_process_task() != in_child) {
            std::this_thread::sleep_for(std::chrono::milliseconds(20));
            return "quick";
          }
          const bool inside = in_process_map_tasks();
          const auto t0 = std::chrono::steady_clock::now();
          int got = 0;
          while ((got = claim_idle_process_cores(2)) == 0 &&
                 std::chrono::steady_clock::now() - t0 < std::chrono::seconds(10))
            std::this_thread::sleep_for(std::chrono::milliseconds(1));
          release_idle_process_cores(got);
          std::mutex mu;
          std::set<std::thread::id> threads;
          parallel_for(
              2,
              [&](size_t) {
                std::this_thread::sleep_for(std::chrono::milliseconds(100));
                std::lock_guard<std::mutex> lock(mu);
                threads.insert(std::this_thread::get_id());
              },
              2);
          const int after = claim_idle_process_cores(2);  // given back by the parallel_for
          release_idle_process_cores(after);
          return std::to_string(inside) + " claimed " + std::to_string(got) + ", threads " +
                 std::to_string(threads.size()) + ", back " + std::to_string(after);
        },
        2);
    REQUIRE(out);
    INFO((in_child ? "in the child: " : "on this process: ") << (*out)[0] << " | " << (*out)[1]);
    const std::multiset<std::string> got(out->begin(), out->end());
    CHECK(got == std::multiset<std::string>{"quick", "1 claimed 1, threads 2, back 1"});
  }
  CHECK_FALSE(in_process_map_tasks());
}

namespace {
std::atomic<bool> g_stop{false};
extern "C" void on_usr1(int) { g_stop.store(true); }
}  // namespace

TEST_CASE("process_map: signal_process_tasks reaches the children's tasks", "[parallel][process]") {
  // The task this process runs waits 200 ms (the child takes the other), then signals the
  // children; the task in the child waits for its own process's flag (at most 10 s).
  AllowProcesses allow;
  struct sigaction sa {
  }, prev{};
  sa.sa_handler = on_usr1;
  sigemptyset(&sa.sa_mask);
  sigaction(SIGUSR1, &sa, &prev);
  g_stop.store(false);
  const auto out = process_map(
      2,
      [](size_t) -> std::string {
        if (!in_process_task()) {
          std::this_thread::sleep_for(std::chrono::milliseconds(200));
          signal_process_tasks(SIGUSR1);
          return "signalled";
        }
        const auto t0 = std::chrono::steady_clock::now();
        while (!g_stop.load() && std::chrono::steady_clock::now() - t0 < std::chrono::seconds(10))
          std::this_thread::sleep_for(std::chrono::milliseconds(1));
        return g_stop.load() ? "stopped in a child" : "not reached";
      },
      2);
  sigaction(SIGUSR1, &prev, nullptr);
  REQUIRE(out);
  const std::multiset<std::string> got(out->begin(), out->end());
  CHECK(got == std::multiset<std::string>{"signalled", "stopped in a child"});
}

TEST_CASE("Bytes: values, strings and vectors back bit for bit; a truncated record throws",
          "[process]") {
  const double neg_zero = -0.0, tiny = std::numeric_limits<double>::denorm_min();
  const std::vector<double> v = {1.0 / 3.0, neg_zero, tiny, std::nan("0x5a")};
  const std::string text("a\0b", 3);
  Bytes b;
  b.put(42L);
  b.put(v);
  b.put(text);
  b.put(true);
  const std::string bytes = std::move(b).str();
  BytesReader r(bytes);
  long n = 0;
  std::vector<double> v2;
  std::string t2;
  bool flag = false;
  r.get(n);
  r.get(v2);
  r.get(t2);
  r.get(flag);
  CHECK(n == 42);
  REQUIRE(v2.size() == v.size());
  CHECK(std::memcmp(v2.data(), v.data(), v.size() * sizeof(double)) == 0);
  CHECK(t2 == text);
  CHECK(flag);
  const std::string cut = bytes.substr(0, bytes.size() - 3);
  BytesReader rc(cut);
  rc.get(n);
  rc.get(v2);
  CHECK_THROWS_WITH(rc.get(t2), Catch::Contains("truncated"));
}
