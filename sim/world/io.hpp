// Small file helpers shared by every module that writes outputs.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace bevsim {

// Writes `contents` to `path` atomically: a temporary file in the same folder, flushed, then
// renamed over `path`. A reader sees the old file or the new one, never a half-written file.
// A `path` that is a symbolic link keeps it: the link's target is the file replaced.
// Creates missing parent folders. Throws bevsim::Error naming the path on failure.
void write_file_atomic(const std::string& path, const std::string& contents);

// Files that replace earlier ones together: `add` writes each one's temporary file at once (as
// write_file_atomic does), and `commit` renames them all into place. A failure while adding (a
// full disk, a folder where a file goes) throws and leaves every earlier file as it was, so a
// folder of outputs never holds a mix of two runs; the renames of `commit` need no space. The
// destructor removes the temporaries of a set that was never committed.
class AtomicFileSet {
 public:
  AtomicFileSet() = default;
  AtomicFileSet(const AtomicFileSet&) = delete;
  AtomicFileSet& operator=(const AtomicFileSet&) = delete;
  ~AtomicFileSet();
  void add(const std::string& path, const std::string& contents);
  void commit();

 private:
  struct Staged {
    std::string temporary, path;
  };
  std::vector<Staged> staged_;
};

// The start of the temporary names that write_file_atomic uses for `path`: `<path>.tmp.`, to which
// it adds its pid. A file name too long for that (names have at most 255 bytes) is cut, so that
// every legal `path` can be written.
std::string atomic_temporary_prefix(const std::string& path);

// Reads a whole file. Throws bevsim::Error naming the path when it is missing, a folder, or
// cannot be read.
std::string read_file(const std::string& path);
// The same for a file that must be a regular one (a checkpoint, a model config): a FIFO or a
// device is refused, "<path>: <what> is not a regular file", instead of blocking on it.
std::string read_regular_file(const std::string& path, const std::string& what);
// Why `path`, which std::filesystem::exists says is not there, cannot be found: `plain` ("no such
// file", "file not found"), unless it is a symbolic link whose chain loops ("too many levels of
// symbolic links") or ends at nothing ("a symbolic link to nothing"): `ls` shows those.
std::string not_found_reason(const std::string& path, const std::string& plain);

// ---- output paths built from input -----------------------------------------------------------

// Why `name` cannot be one component of a file name that bevsim writes (a scenario name becomes
// trajectories/<name>-s<seed>.json), or "" when it can: 1 to 128 characters of A-Z a-z 0-9 and
// `_ - . +`, not starting with `.` (so no `..`, no `/`, no hidden file).
std::string file_name_problem(const std::string& name);

// `dir`/`relative`, after checking that the result stays inside `dir`: `relative` must not be
// absolute and no component may be `..`. Throws bevsim::Error naming both otherwise. Every output
// path that comes from input (a scenario name, a seed) goes through this.
std::string path_inside(const std::string& dir, const std::string& relative);

// Makes the output folder `dir` (and its parents) and checks, by creating and removing a probe
// file, that files can be written in it, before any work is done. Throws bevsim::Error
// "<what>: <dir>: why" (`what` is the flag, e.g. "--out"): not a folder, read-only, no space.
// It then locks the folder (flock on the folder itself, held until the process exits) so that
// two bevsim commands never write the same outputs at once: the second one gets "<what>: <dir>:
// in use by another bevsim command". The lock is per process tree: a folder this process (or
// the parent that forked it) already holds is not locked again. The ranks of one `mpirun` share
// their outputs: they pass `OutputLock::shared`, which admits other shared holders only.
enum class OutputLock { exclusive, shared };
void prepare_output_dir(const std::string& dir, const std::string& what,
                        OutputLock lock = OutputLock::exclusive);

// The same for an output file: `path` must not be a folder, and its folder must be writable.
// Its lock is the hidden file `.<name>.lock` beside it, removed at a normal exit (one left by a
// killed command is taken over by the next).
void prepare_output_file(const std::string& path, const std::string& what,
                         OutputLock lock = OutputLock::exclusive);
// Drops every output lock of this process and removes its lock files, for an exit that skips
// static destructors (std::_Exit). Later prepare_output_* calls lock again.
void release_output_locks();

// A file a command reads or writes, named by the flag that gave it ("--out", "--data",
// "the baseline", "<out>/results.json").
struct NamedPath {
  std::string what;
  std::string path;
  bool output = false;  // the command writes it
};
// Throws bevsim::Error "<what>: <path> is also <other what> (<other path>); ..." (the output
// named first) when an output of `paths` names the same file as another path (compared after
// resolving `.`, `..` and symlinks, so that an output never overwrites an input, or another
// output of the same command). Two inputs may coincide. Empty paths are skipped.
void check_distinct_files(const std::vector<NamedPath>& paths);
// True when `path` is `folder` or lies somewhere below it (compared after resolving `.`, `..`
// and symlinks).
bool lies_inside(const std::string& path, const std::string& folder);

// FNV-1a 64-bit hash of bytes, as 16 lowercase hex digits. Used for content hashes of networks
// and determinism checks (not for security).
std::string fnv1a_hex(std::string_view bytes);
// The same hash as a number, continuing from `state`: hashing a file's parts in order, each
// from the state the last one left, gives the hash of the whole file. The start state is a digit
// short of FNV's published offset basis (14695981039346656037); it stays, since every stored
// hash (networks in logs, checkpoint checksums, the shipped model's) was made with it.
inline constexpr std::uint64_t kFnv1aOffsetBasis = 1469598103934665603ull;
std::uint64_t fnv1a(std::string_view bytes, std::uint64_t state = kFnv1aOffsetBasis);
// 16 lowercase hex digits.
std::string hex16(std::uint64_t value);

// SHA-256 would be nicer for provenance, but FNV-1a is enough to detect a changed file and needs
// no extra dependency.
std::string file_hash(const std::string& path);

}  // namespace bevsim
