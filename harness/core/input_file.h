#pragma once
// Inputs are read only from regular files of a bounded size: a FIFO would block for ever and a device
// such as /dev/zero never ends. Every failure is an InputError naming the path and what it was for.
#include <cstdint>
#include <string>

namespace shadebench {

constexpr uintmax_t kMiB = uintmax_t{1} << 20;

// Whether `path` names anything (links followed): false where nothing is there; where the path cannot
// be looked up at all (a name longer than the system allows, a loop of links, no permission) an
// InputError naming the path, its role and the system's reason, never an exception of another kind.
// The one look-up of a path the user gave, before any other.
bool input_exists(const std::string& path, const std::string& what);
// Throws unless `path` is (or links to) a regular file of at most `max_bytes`; `what` names its role
// ("scene file", "OBJ file", ...). Checks without opening, so that a FIFO is never opened.
void require_regular_file(const std::string& path, uintmax_t max_bytes, const std::string& what);
// Reads the whole file after the same checks, opened without blocking and checked again once open.
std::string read_regular_file(const std::string& path, uintmax_t max_bytes, const std::string& what);
// The whole of an open descriptor's file, after the same checks by fstat; `path` is the name to show.
std::string read_open_file(int fd, const std::string& path, uintmax_t max_bytes, const std::string& what);

}  // namespace shadebench
