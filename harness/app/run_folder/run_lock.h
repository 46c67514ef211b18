#pragma once
// One run at a time owns a run folder: an flock(2) on DIR/.lock, which the kernel releases when the
// process ends, so that a crash leaves no stale lock. The processes a run starts (--processes, ab) are
// its children: a child that finds the lock held by its own parent goes on under the parent's lock.
#include <string>

namespace shadebench {

constexpr const char* kLockFile = ".lock";

// Locks `dir` (which must exist) for the rest of this process; a second call for the same folder is a
// no-op. Throws InputError "'DIR' is in use by another shadebench run (pid N)" when another process
// holds it. Then removes the temporaries an interrupted writer left in DIR and DIR/images.
void lock_run_folder(const std::string& dir);

// Whether `dir` holds nothing but what a run leaves before its meta.json exists (empty tables, an
// images folder without images, the lock, temporaries): a start that was interrupted, safe to reuse.
bool holds_only_run_leftovers(const std::string& dir);

}  // namespace shadebench
