#pragma once
// One run at a time owns a run folder: an flock(2) on DIR/.lock, which the kernel releases when the
// process ends, so that a crash leaves no stale lock. The processes a run starts (--processes, ab) are
// its children: each is handed the parent's locked descriptor and goes on under the parent's lock.
#include <string>

namespace shadebench {

constexpr const char* kLockFile = ".lock";

// Locks `dir` (which must exist) for the rest of this process; a second call for the same folder is a
// no-op. Throws InputError "'DIR' is in use by another shadebench run (pid N)" when another process
// holds it. A process that a run started takes its parent's lock instead, from the descriptor the parent
// handed it (run_lock_descriptor): never from a pid read from a file. Nothing in the folder changes.
void lock_run_folder(const std::string& dir);
// Once the run's checks have passed: writes this process's pid to DIR/.lock (for the message a second
// run gets) and removes the temporaries an interrupted writer left in DIR, images/ and scenes/. So a
// refused start changes nothing in the folder. Called by the process that works in the folder, once
// its own checks (its context, machine and binary) have passed; a second call is a no-op.
void claim_run_folder(const std::string& dir);
// The descriptor of this process's lock on `dir` (-1: none), and the environment variable through
// which a child is told its number (harness/app/sweep/processes.cpp keeps it open across exec).
int run_lock_descriptor(const std::string& dir);
const char* run_lock_variable();

// Whether `dir` holds nothing but what a run leaves before its meta.json exists (empty tables, an
// images folder without images, the lock, temporaries): a start that was interrupted, safe to reuse.
bool holds_only_run_leftovers(const std::string& dir);

}  // namespace shadebench
