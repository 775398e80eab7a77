#include "sim/world/io.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>
#include <sstream>

#include "sim/world/error.hpp"

namespace bevsim {

std::string atomic_temporary_prefix(const std::string& path) {
  // ".tmp." and a pid of up to 7 digits (Linux's pid_max is at most 4194304) after the name.
  constexpr std::size_t kLongestName = 255 - 12;
  const std::size_t slash = path.rfind('/');
  const std::size_t name_start = slash == std::string::npos ? 0 : slash + 1;
  const std::size_t keep = std::min(path.size() - name_start, kLongestName);
  return path.substr(0, name_start + keep) + ".tmp.";
}

namespace {

// The file that writing `path` must replace: a symbolic link's target (so that the link stays
// a link and its target gets the new contents), else `path` itself.
std::string written_file(const std::string& path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (fs::is_symlink(path, ec) && fs::exists(path, ec)) {
    const fs::path real = fs::canonical(path, ec);
    if (!ec) return real.string();
  }
  return path;
}

// Writes `contents` to `path`'s temporary file (flushed to disk) and returns its name.
std::string write_temporary(const std::string& path, const std::string& contents) {
  namespace fs = std::filesystem;
  const fs::path target(path);
  std::error_code ec;
  if (target.has_parent_path()) {
    fs::create_directories(target.parent_path(), ec);
    if (ec)
      throw Error(path + ": cannot create its folder " + target.parent_path().string() + ": " +
                  ec.message());
  }
  if (fs::is_directory(target, ec)) throw Error(path + ": cannot write: it is a folder");
  // A device or FIFO would be replaced by a regular file (the write renames into place).
  if (fs::exists(fs::symlink_status(target, ec)) && !fs::is_regular_file(target, ec) && !fs::is_symlink(target, ec))
    throw Error(path + ": cannot write: it exists and is not a regular file (a device, FIFO or socket)");
  const std::string tmp = atomic_temporary_prefix(path) + std::to_string(::getpid());
  std::FILE* f = std::fopen(tmp.c_str(), "wb");
  if (!f) throw Error(path + ": cannot write: " + std::strerror(errno));
  const bool ok = std::fwrite(contents.data(), 1, contents.size(), f) == contents.size() &&
                  std::fflush(f) == 0 && ::fsync(fileno(f)) == 0;
  const int saved = errno;
  std::fclose(f);
  if (!ok) {
    std::remove(tmp.c_str());
    throw Error(path + ": cannot write: " + std::strerror(saved));
  }
  return tmp;
}

void rename_into_place(const std::string& tmp, const std::string& path) {
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    const int saved = errno;
    std::remove(tmp.c_str());
    throw Error(path + ": cannot rename into place: " + std::strerror(saved));
  }
}

}  // namespace

void write_file_atomic(const std::string& path, const std::string& contents) {
  const std::string file = written_file(path);
  rename_into_place(write_temporary(file, contents), file);
}

AtomicFileSet::~AtomicFileSet() {
  for (const Staged& s : staged_) std::remove(s.temporary.c_str());
}

void AtomicFileSet::add(const std::string& path, const std::string& contents) {
  const std::string file = written_file(path);
  const std::string tmp = write_temporary(file, contents);
  // A path added twice keeps its last contents (the temporary's name is the same).
  if (std::none_of(staged_.begin(), staged_.end(), [&](const Staged& s) { return s.temporary == tmp; }))
    staged_.push_back({tmp, file});
}

void AtomicFileSet::commit() {
  std::vector<Staged> staged;
  staged.swap(staged_);
  for (std::size_t i = 0; i < staged.size(); ++i) {
    try {
      rename_into_place(staged[i].temporary, staged[i].path);
    } catch (...) {
      for (std::size_t j = i + 1; j < staged.size(); ++j) std::remove(staged[j].temporary.c_str());
      throw;
    }
  }
}

std::string not_found_reason(const std::string& path, const std::string& plain) {
  namespace fs = std::filesystem;
  std::error_code ec;
  (void)fs::status(path, ec);
  if (ec == std::errc::too_many_symbolic_link_levels) return "too many levels of symbolic links (a link loop)";
  std::error_code link_ec;
  if (fs::is_symlink(fs::symlink_status(path, link_ec))) return "a symbolic link to nothing (its target is missing)";
  return plain;
}

std::string read_file(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw Error(path + ": is a folder, not a file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(path + ": cannot open: " + std::strerror(errno));
  const auto size = std::filesystem::is_regular_file(path, ec) ? std::filesystem::file_size(path, ec) : 0;
  if (!ec && size > 0) {  // a file with a size: one read into a string of that size
    std::string text(size, '\0');
    in.read(text.data(), static_cast<std::streamsize>(size));
    if (in.bad()) throw Error(path + ": cannot read: " + std::strerror(errno));
    text.resize(static_cast<std::size_t>(in.gcount()));
    return text;
  }
  std::ostringstream ss;  // empty, or a pipe or a device: read as a stream
  ss << in.rdbuf();
  if (in.bad()) throw Error(path + ": cannot read: " + std::strerror(errno));
  return ss.str();
}

std::string read_regular_file(const std::string& path, const std::string& what) {
  std::error_code ec;
  if (std::filesystem::exists(path, ec) && !std::filesystem::is_directory(path, ec) &&
      !std::filesystem::is_regular_file(path, ec))
    throw Error(path + ": " + what + " is not a regular file (a FIFO, device or socket)");
  return read_file(path);
}

std::string file_name_problem(const std::string& name) {
  constexpr std::size_t kMaxLength = 128;
  if (name.empty()) return "must not be empty";
  if (name.size() > kMaxLength)
    return "is longer than " + std::to_string(kMaxLength) + " characters";
  if (name[0] == '.') return "must not start with `.`";
  for (const char c : name) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                    c == '_' || c == '-' || c == '.' || c == '+';
    if (!ok) {
      const std::string shown = c == '/'                  ? "`/`"
                                : (c >= 0x20 && c < 0x7f) ? "`" + std::string(1, c) + "`"
                                                          : "a control or non-ASCII byte";
      return "holds " + shown + " (file names allow A-Z a-z 0-9 _ - . +)";
    }
  }
  return "";
}

std::string path_inside(const std::string& dir, const std::string& relative) {
  namespace fs = std::filesystem;
  const fs::path rel(relative);
  bool escapes = rel.empty() || rel.is_absolute() || rel.has_root_name();
  for (const fs::path& part : rel)
    if (part == "..") escapes = true;
  if (escapes) throw Error(dir + ": the output path `" + relative + "` would leave this folder");
  return (fs::path(dir) / rel).string();
}

namespace {

// Creates and removes a file in `dir`: the only reliable test that files can be written there
// (access(2) says yes to root on a read-only mount, and no to nothing else it should).
void probe_writable(const std::string& dir, const std::string& what) {
  std::string probe = (std::filesystem::path(dir) / ".bevsim-write-test.XXXXXX").string();
  const int fd = ::mkstemp(probe.data());
  if (fd < 0)
    throw Error(what + ": " + dir + ": cannot write in this folder: " + std::strerror(errno));
  ::close(fd);
  ::unlink(probe.c_str());
}

// The output locks this process holds, by resolved path. They live until the process exits (the
// kernel drops a flock with its last descriptor), except that a lock file beside an output file is
// removed at a normal exit by the process that made it, not by a worker forked from it.
class OutputLocks {
 public:
  static OutputLocks& instance() {
    static OutputLocks locks;
    return locks;
  }
  // Locks `lock_path` (a folder, or the lock file to create) for `shown`, unless this process
  // already holds it.
  void take(const std::string& lock_path, bool is_lock_file, OutputLock kind, const std::string& shown,
            const std::string& what) {
    std::lock_guard<std::mutex> guard(mutex_);
    if (held_.count(lock_path)) return;
    for (int attempt = 0; attempt < 8; ++attempt) {
      const int fd = is_lock_file ? ::open(lock_path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644)
                                  : ::open(lock_path.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
      if (fd < 0)
        throw Error(what + ": " + shown + ": cannot open " + (is_lock_file ? "its lock file " + lock_path : "the folder") +
                    " to lock it: " + std::strerror(errno));
      if (::flock(fd, (kind == OutputLock::shared ? LOCK_SH : LOCK_EX) | LOCK_NB) != 0) {
        const int err = errno;
        ::close(fd);
        if (err == EWOULDBLOCK)
          throw Error(what + ": " + shown +
                      ": in use by another bevsim command, which is writing it now; wait for it to end or "
                      "choose another " + what);
        throw Error(what + ": " + shown + ": cannot lock it: " + std::strerror(err));
      }
      // A lock file that its last holder removed between our open and our lock is not the one
      // at `lock_path` any more: open the new one.
      struct stat opened {}, named {};
      if (is_lock_file && (::fstat(fd, &opened) != 0 || ::stat(lock_path.c_str(), &named) != 0 ||
                           opened.st_ino != named.st_ino || opened.st_dev != named.st_dev)) {
        ::close(fd);
        continue;
      }
      held_[lock_path] = Held{fd, is_lock_file, ::getpid()};
      return;
    }
    throw Error(what + ": " + shown + ": cannot lock it: its lock file " + lock_path + " keeps being replaced");
  }
  ~OutputLocks() { release(); }
  void release() {
    std::lock_guard<std::mutex> guard(mutex_);
    for (const auto& [path, held] : held_) {
      // A shared lock file stays while another rank holds it.
      if (held.lock_file && held.owner == ::getpid() && ::flock(held.fd, LOCK_EX | LOCK_NB) == 0)
        ::unlink(path.c_str());
      ::close(held.fd);
    }
    held_.clear();
  }

 private:
  struct Held {
    int fd;
    bool lock_file;
    pid_t owner;
  };
  std::mutex mutex_;
  std::map<std::string, Held> held_;
};

std::string resolved_path(const std::string& path) {
  std::error_code ec;
  std::filesystem::path r = std::filesystem::weakly_canonical(std::filesystem::absolute(path, ec), ec);
  if (ec) r = std::filesystem::absolute(path).lexically_normal();
  return r.string();
}

}  // namespace

void release_output_locks() { OutputLocks::instance().release(); }

void prepare_output_dir(const std::string& dir, const std::string& what, OutputLock lock) {
  namespace fs = std::filesystem;
  if (dir.empty()) throw Error(what + ": the output folder is empty");
  std::error_code ec;
  if (fs::exists(dir, ec) && !fs::is_directory(dir, ec))
    throw Error(what + ": " + dir + ": exists and is not a folder");
  if (fs::is_symlink(fs::symlink_status(dir, ec)) && !fs::exists(dir, ec))
    throw Error(what + ": " + dir + ": a symbolic link to " + fs::read_symlink(dir, ec).string() +
                ", which does not exist");
  fs::create_directories(dir, ec);
  if (ec) throw Error(what + ": " + dir + ": cannot create the folder: " + ec.message());
  probe_writable(dir, what);
  OutputLocks::instance().take(resolved_path(dir), false, lock, dir, what);
}

void prepare_output_file(const std::string& path, const std::string& what, OutputLock lock) {
  namespace fs = std::filesystem;
  if (path.empty()) throw Error(what + ": the output file name is empty");
  if (path.back() == '/') throw Error(what + ": " + path + ": ends with `/`, so it names a folder; give a file name");
  std::error_code ec;
  if (fs::is_directory(path, ec)) throw Error(what + ": " + path + ": is a folder, not a file");
  if (fs::exists(path, ec) && !fs::is_regular_file(path, ec))
    throw Error(what + ": " + path + ": exists and is not a regular file (a device, FIFO or socket)");
  const fs::path parent = fs::path(path).parent_path();
  const std::string folder = parent.empty() ? "." : parent.string();
  if (fs::exists(folder, ec) && !fs::is_directory(folder, ec))
    throw Error(what + ": " + path + ": " + folder + " is not a folder");
  fs::create_directories(folder, ec);
  if (ec) throw Error(what + ": " + path + ": cannot create its folder: " + ec.message());
  probe_writable(folder, what + ": " + path);
  const std::filesystem::path file = resolved_path(path);
  constexpr std::size_t kLongestName = 255 - 6;  // "." and ".lock" around it
  const std::string lock_file =
      (file.parent_path() / ("." + file.filename().string().substr(0, kLongestName) + ".lock")).string();
  OutputLocks::instance().take(lock_file, true, lock, path, what);
}

void check_distinct_files(const std::vector<NamedPath>& paths) {
  namespace fs = std::filesystem;
  std::vector<fs::path> resolved;
  for (const NamedPath& p : paths) resolved.push_back(p.path.empty() ? fs::path() : fs::path(resolved_path(p.path)));
  for (std::size_t i = 0; i < paths.size(); ++i) {
    for (std::size_t j = 0; j < i; ++j) {
      if (paths[i].path.empty() || paths[j].path.empty() || resolved[i] != resolved[j]) continue;
      if (!paths[i].output && !paths[j].output) continue;
      const NamedPath& out = paths[i].output ? paths[i] : paths[j];  // named first: it is the one to change
      const NamedPath& other = paths[i].output ? paths[j] : paths[i];
      throw Error(out.what + ": " + out.path + " is also " + other.what + " (" + other.path +
                  "); writing it would destroy the other, so give another file");
    }
  }
}

bool lies_inside(const std::string& path, const std::string& folder) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::path p = fs::weakly_canonical(path, ec);
  if (ec) return false;
  const fs::path f = fs::weakly_canonical(folder, ec);
  if (ec) return false;
  auto pi = p.begin();
  for (auto fi = f.begin(); fi != f.end(); ++fi, ++pi) {
    if (fi->empty()) continue;  // the trailing "" of a path that ends in a separator
    if (pi == p.end() || *pi != *fi) return false;
  }
  return true;
}

std::uint64_t fnv1a(std::string_view bytes, std::uint64_t state) {
  for (unsigned char c : bytes) {
    state ^= c;
    state *= 1099511628211ull;
  }
  return state;
}

std::string hex16(std::uint64_t value) {
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(value));
  return buf;
}

std::string fnv1a_hex(std::string_view bytes) { return hex16(fnv1a(bytes)); }

std::string file_hash(const std::string& path) { return fnv1a_hex(read_file(path)); }

}  // namespace bevsim
