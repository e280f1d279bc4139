#pragma once
// process_map: tasks in processes of their own (fork), for work whose libraries serialise the
// threads of one process. Ipopt 3.11's MUMPS is not thread-safe, so every Ipopt step of a
// process holds one lock (tune/ipopt_solver.cpp): two Ipopt multistarts on two threads take
// turns in MUMPS (a third of a solve), on two processes they do not.
//
// Opt-in per process (allow_process_tasks): a fork copies only the calling thread, so a process
// whose other threads may hold locks or resources (a Python interpreter, an MPI rank, a library
// user's own threads) must not fork under them. The gts command line allows it for `gts tune`
// alone; everywhere else process_map declines and the caller uses threads (model/parallel.hpp).
//
// Determinism: a task is a function of its index and of the memory the fork copied, so its
// result is the one this process would have computed (bit for bit: the same code on the same
// data), whichever process runs it.
#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace gts {

// Allows or forbids process_map in this process (default: forbidden).
void allow_process_tasks(bool allowed);
bool process_tasks_allowed();

// True in a child of process_map, while it runs its tasks (a task may keep quiet there: its
// output would interleave with the parent's).
bool in_process_task();

// Idle cores of the process_map whose tasks this thread runs (on the parent or in a child):
// one per process that has run out of tasks. A task still running may claim them for its
// parallel_for calls (model/parallel.hpp does), so the last, longest task of a map gets the
// cores the others left; it returns them when its loop ends.
// - in_process_map_tasks: this thread runs tasks of a process_map.
// - claim_idle_process_cores: takes up to `wanted` of them (0 outside such tasks).
// - release_idle_process_cores: gives `n` claimed cores back.
bool in_process_map_tasks();
int claim_idle_process_cores(int wanted);
void release_idle_process_cores(int n);

// Sends `sig` to the children of the process_map calls under way (async-signal-safe: a signal
// handler forwards SIGINT/SIGTERM with it, so `kill -INT` of the parent stops its children's
// tasks as it stops its own; Ctrl-C reaches the whole process group anyway).
void signal_process_tasks(int sig) noexcept;

// Runs task(i) for every i in [0, n) on this process and up to `processes` − 1 forked children,
// handing out the indices in increasing order through a counter the processes share; each
// task's result is its bytes, returned in index order.
// - nullopt, nothing run: not allowed, processes or n below 2, inside a parallel_for, or
//   the first fork failed.
// - A task that throws in a child, or whose child died before reporting it, is run again on
//   this process after the others; the exception of the lowest index that throws here is
//   rethrown, as a serial loop would throw it.
// The children end with _exit once the counter is used up: no destructor, atexit handler or
// stdio flush of the parent's state runs twice.
std::optional<std::vector<std::string>> process_map(
    std::size_t n, const std::function<std::string(std::size_t)>& task, int processes);

}  // namespace gts
