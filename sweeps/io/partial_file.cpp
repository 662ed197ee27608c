#include "partial_file.hpp"

#include <cerrno>
#include <cstring>
#include <system_error>
#include <utility>

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

namespace stringbed::sweeps {
namespace {

[[noreturn]] void fail(const std::filesystem::path& path, std::string_view what, int error)
{
    throw IoError(path.string() + ": cannot " + std::string(what) + ": " + std::strerror(error));
}

/// Takes the exclusive lock of the open `fd` without waiting: 0 when taken. Throws OutputBusy
/// when another process holds it; on another failure returns its errno. Closes `fd` unless taken.
int lock_or_busy(int fd, const std::filesystem::path& partial)
{
    if (::flock(fd, LOCK_EX | LOCK_NB) == 0) {
        return 0;
    }
    const int error = errno;
    ::close(fd);
    if (error == EWOULDBLOCK) {
        throw OutputBusy(partial.string() + ": another stringbed process is writing this directory");
    }
    return error;
}

/// Opens `partial` for writing and locks it; throws OutputBusy when another process holds it.
int open_locked(const std::filesystem::path& partial, int flags)
{
    // Not through a symbolic link: a partial file is the run's own, inside its folder.
    const int fd = ::open(partial.c_str(), O_WRONLY | O_CLOEXEC | O_NOFOLLOW | flags, 0644);
    if (fd < 0) {
        const int error = errno;
        struct stat status {};
        if (error == ELOOP && ::lstat(partial.c_str(), &status) == 0 && S_ISLNK(status.st_mode)) {
            throw IoError(partial.string() + ": is a symbolic link, not a file this tool wrote; remove it");
        }
        fail(partial, flags & O_CREAT ? "create" : "open", error);
    }
    if (const int error = lock_or_busy(fd, partial); error != 0) {
        fail(partial, "lock", error);
    }
    return fd;
}

}  // namespace

std::filesystem::path partial_path(const std::filesystem::path& dir, std::string_view name)
{
    std::string file_name;
    file_name.reserve(name.size() + 9);
    file_name.append(".").append(name).append(".partial");
    return dir / file_name;
}

void write_all(int fd, std::string_view data, const std::filesystem::path& path)
{
    while (!data.empty()) {
        const ssize_t written = ::write(fd, data.data(), data.size());
        if (written < 0) {
            if (errno == EINTR) {
                continue;
            }
            fail(path, "write", errno);
        }
        data.remove_prefix(static_cast<std::size_t>(written));
    }
}

PartialFile::PartialFile(int fd, std::filesystem::path partial, std::filesystem::path final_path)
    : m_fd(fd), m_partial(std::move(partial)), m_final(std::move(final_path))
{
}

PartialFile PartialFile::create(const std::filesystem::path& dir, std::string_view name)
{
    const auto partial = partial_path(dir, name);
    PartialFile file(open_locked(partial, O_CREAT), partial, dir / std::string(name));
    if (::ftruncate(file.m_fd, 0) != 0) {  // only once the lock is held
        fail(partial, "truncate", errno);
    }
    return file;
}

PartialFile PartialFile::reopen(const std::filesystem::path& dir, std::string_view name,
                                std::uintmax_t keep_bytes)
{
    const auto partial = partial_path(dir, name);
    const int fd = open_locked(partial, 0);
    PartialFile file(fd, partial, dir / std::string(name));
    if (::ftruncate(fd, static_cast<off_t>(keep_bytes)) != 0) {
        fail(partial, "truncate", errno);
    }
    if (::lseek(fd, 0, SEEK_END) < 0) {
        fail(partial, "seek", errno);
    }
    return file;
}

PartialFile::PartialFile(PartialFile&& other) noexcept
    : m_fd(std::exchange(other.m_fd, -1)),
      m_partial(std::move(other.m_partial)),
      m_final(std::move(other.m_final))
{
}

PartialFile& PartialFile::operator=(PartialFile&& other) noexcept
{
    if (this != &other) {
        close_quietly();
        m_fd = std::exchange(other.m_fd, -1);
        m_partial = std::move(other.m_partial);
        m_final = std::move(other.m_final);
    }
    return *this;
}

PartialFile::~PartialFile() { close_quietly(); }

void PartialFile::close_quietly() noexcept
{
    if (m_fd >= 0) {
        ::close(m_fd);
        m_fd = -1;
    }
}

void PartialFile::append(std::string_view data) { write_all(m_fd, data, m_partial); }

void PartialFile::sync()
{
    // The descriptor stays open, and with it the lock, until publish() has renamed the file: a
    // second writer is refused until then.
    if (::fsync(m_fd) != 0) {
        fail(m_partial, "sync", errno);
    }
}

void PartialFile::publish()
{
    std::error_code error;
    std::filesystem::rename(m_partial, m_final, error);
    if (error) {
        throw IoError(m_final.string() + ": cannot rename from " + m_partial.filename().string() +
                      ": " + error.message());
    }
    // The data reached the disk with fsync; closing a synced descriptor cannot lose it.
    close_quietly();
    m_partial.clear();  // published: nothing left to discard
    // The rename is an entry of the directory: sync that too, so that after a power loss the
    // files a run published are there in the order it published them (manifest.json last).
    sync_directory(m_final.has_parent_path() ? m_final.parent_path() : std::filesystem::path("."));
}

void sync_directory(const std::filesystem::path& dir)
{
    const int fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (fd < 0) {
        // A directory this process may write but not read (mode 0300) cannot be opened to sync:
        // the renames in it stand, as a file system that cannot sync a directory keeps them.
        return;
    }
    // A file system that cannot sync a directory (EINVAL) keeps its entries as it keeps them.
    const int synced = ::fsync(fd);
    const int error = errno;
    ::close(fd);
    if (synced != 0 && error != EINVAL) {
        fail(dir, "sync", error);
    }
}

void PartialFile::commit()
{
    sync();
    publish();
}

void PartialFile::discard() noexcept
{
    close_quietly();
    if (!m_partial.empty()) {
        std::error_code ignored;
        std::filesystem::remove(m_partial, ignored);
    }
}

void remove_leftover_partial(const std::filesystem::path& dir, std::string_view name)
{
    const auto partial = partial_path(dir, name);
    const int fd = ::open(partial.c_str(), O_WRONLY | O_CLOEXEC | O_NOFOLLOW);
    if (fd < 0) {
        if (errno == ELOOP) {  // a link is no file a process writes (open_locked refuses it)
            std::error_code ignored;
            std::filesystem::remove(partial, ignored);
        }
        return;  // none there, or one this process cannot open: the run's own create will say
    }
    if (lock_or_busy(fd, partial) != 0) {
        return;
    }
    ::unlink(partial.c_str());  // while the lock is held: no writer can have it open
    ::close(fd);
}

PartialLocks PartialLocks::take(const std::filesystem::path& dir, const std::vector<std::string>& names)
{
    PartialLocks locks;
    for (const std::string& name : names) {
        const auto partial = partial_path(dir, name);
        const int fd = ::open(partial.c_str(), O_WRONLY | O_CLOEXEC | O_NOFOLLOW);
        if (fd < 0) {
            if (errno == ELOOP) locks.m_links.push_back(partial);
            if (errno != ENOENT && errno != ELOOP) fail(partial, "open", errno);
            continue;
        }
        if (const int error = lock_or_busy(fd, partial); error != 0) {  // OutputBusy: the taken ones are released
            fail(partial, "lock", error);
        }
        locks.m_held.emplace_back(fd, partial);
    }
    return locks;
}

bool PartialLocks::lock_file(const std::filesystem::path& file)
{
    const int fd = ::open(file.c_str(), O_RDONLY | O_CLOEXEC | O_NOFOLLOW);
    if (fd < 0) {
        if (errno != ENOENT) fail(file, "open", errno);
        return false;
    }
    if (const int error = lock_or_busy(fd, file); error != 0) fail(file, "lock", error);
    m_files.push_back(fd);
    return true;
}

PartialLocks::PartialLocks(PartialLocks&& other) noexcept
    : m_held(std::move(other.m_held)), m_links(std::move(other.m_links)), m_files(std::move(other.m_files))
{
    other.m_held.clear();
    other.m_files.clear();
}

PartialLocks::~PartialLocks()
{
    for (const auto& [fd, path] : m_held) ::close(fd);
    for (const int fd : m_files) ::close(fd);
}

void PartialLocks::remove_all()
{
    for (const auto& [fd, path] : m_held) {
        if (::unlink(path.c_str()) != 0 && errno != ENOENT) fail(path, "remove", errno);
    }
    for (const auto& path : m_links) {
        if (::unlink(path.c_str()) != 0 && errno != ENOENT) fail(path, "remove", errno);
    }
}

void write_file_aside(const std::filesystem::path& dir, std::string_view name, std::string_view text)
{
    PartialFile file = write_synced(dir, name, text);
    try {
        file.publish();
    } catch (...) {
        file.discard();  // a rename that failed leaves no partial file behind
        throw;
    }
}

PartialFile write_synced(const std::filesystem::path& dir, std::string_view name, std::string_view text)
{
    PartialFile file = PartialFile::create(dir, name);
    try {
        file.append(text);
        file.sync();
    } catch (...) {
        file.discard();  // a full disk leaves no partial file behind
        throw;
    }
    return file;
}

std::string error_text(const std::exception& error)
{
    if (const auto* fs = dynamic_cast<const std::filesystem::filesystem_error*>(&error)) {
        const std::string reason = fs->code().message();
        return fs->path1().empty() ? reason : fs->path1().string() + ": " + reason;
    }
    return error.what();
}

void check_output_directory(const std::filesystem::path& dir)
{
    // A file where the folder or one of its parents must be, or a symbolic link to nothing: say
    // which, rather than the system's "Not a directory" or "File exists".
    std::error_code error;
    for (std::filesystem::path at = dir; !at.empty(); at = at.parent_path()) {
        const auto refuse = [&](const char* what) {
            throw OutputPathUnusable(dir.string() + ": cannot create the output directory: " +
                                     (at == dir ? std::string("it is") : at.string() + " is") + what);
        };
        const std::filesystem::file_status status = std::filesystem::status(at, error);
        if (!std::filesystem::exists(status) && std::filesystem::is_symlink(std::filesystem::symlink_status(at, error))) {
            refuse(" a symbolic link to nothing");
        }
        if (std::filesystem::exists(status)) {
            if (!std::filesystem::is_directory(status)) {
                refuse(" a file, not a directory");
            }
            break;
        }
        if (at == at.parent_path()) {
            break;
        }
    }
}

void create_output_directory(const std::filesystem::path& dir)
{
    check_output_directory(dir);
    std::error_code error;
    std::filesystem::create_directories(dir, error);
    if (error) {
        throw IoError(dir.string() + ": cannot create the output directory: " + error.message());
    }
    if (!std::filesystem::is_directory(dir)) {
        throw IoError(dir.string() + ": cannot create the output directory: not a directory");
    }
}

}  // namespace stringbed::sweeps
