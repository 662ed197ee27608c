#pragma once
/// @file
/// Files that appear whole or not at all. A file NAME in DIR is written as DIR/.NAME.partial,
/// every append reaches the operating system at once (a crash of the process loses nothing
/// appended; what the runner has not appended yet is its own), and commit() syncs it, renames it
/// to DIR/NAME and syncs DIR, so that the rename survives a power loss too.

#include <cstdint>
#include <exception>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace stringbed::sweeps {

/// An output file or directory could not be created, written or renamed. The message is one line:
/// the path and the operating system's reason.
class IoError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

/// The output directory cannot be made because of the path given: it is a file, lies under one,
/// or is a symbolic link to nothing. A mistake on the command line (exit 2), not a failed write.
class OutputPathUnusable : public IoError {
public:
    using IoError::IoError;
};

/// One line for what failed: a std::filesystem::filesystem_error as "PATH: REASON" (without the
/// library's "filesystem error: status:" and brackets), any other exception as its what().
[[nodiscard]] std::string error_text(const std::exception& error);

/// DIR/.NAME.partial
[[nodiscard]] std::filesystem::path partial_path(const std::filesystem::path& dir, std::string_view name);

/// Writes all of `data` to the open descriptor `fd` (retrying short writes and EINTR).
/// Throws IoError naming `path` on failure (a full disk: "No space left on device").
void write_all(int fd, std::string_view data, const std::filesystem::path& path);

/// fsync of a directory, which makes the renames and creations in it durable. Throws IoError when
/// the sync fails; a directory that cannot be opened for reading, or a file system that cannot
/// sync one (EINVAL), is left as it is.
void sync_directory(const std::filesystem::path& dir);

/// Another process holds the partial file open for writing (a second run into the same directory).
class OutputBusy : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

/// While open, the partial file is locked (flock, exclusive): a second writer gets OutputBusy
/// instead of interleaving rows or truncating the first one's.
class PartialFile {
public:
    PartialFile() = default;
    /// Creates (or empties) DIR/.NAME.partial.
    static PartialFile create(const std::filesystem::path& dir, std::string_view name);
    /// Opens an existing DIR/.NAME.partial, cuts it to its first `keep_bytes` bytes and appends
    /// after them.
    static PartialFile reopen(const std::filesystem::path& dir, std::string_view name,
                              std::uintmax_t keep_bytes);

    PartialFile(PartialFile&& other) noexcept;
    PartialFile& operator=(PartialFile&& other) noexcept;
    PartialFile(const PartialFile&) = delete;
    PartialFile& operator=(const PartialFile&) = delete;
    /// Closes the descriptor; the partial file stays for a later resume.
    ~PartialFile();

    [[nodiscard]] bool is_open() const { return m_fd >= 0; }
    void append(std::string_view data);
    /// fsync: the partial file is whole on disk. It stays open and locked. Throws IoError.
    void sync();
    /// Renames the synced partial file to its final name, closes it and syncs the directory.
    /// Throws IoError.
    void publish();
    /// sync, then publish.
    void commit();
    /// Closes the file and removes the partial file (an output that is not to be kept).
    void discard() noexcept;

private:
    PartialFile(int fd, std::filesystem::path partial, std::filesystem::path final_path);
    void close_quietly() noexcept;

    int m_fd = -1;
    std::filesystem::path m_partial;
    std::filesystem::path m_final;
};

/// Removes DIR/.NAME.partial, a leftover that no run can continue, unless a process holds it
/// (a merge writes its field and curve partial files before its points one): then throws
/// OutputBusy. A symbolic link there is removed as the link.
void remove_leftover_partial(const std::filesystem::path& dir, std::string_view name);

/// The locks of a folder's partial files, taken together before a caller removes a run there,
/// so that no process starts writing it meanwhile.
class PartialLocks {
public:
    /// Locks each DIR/.NAME.partial of `names` that exists. Throws OutputBusy, holding none, when
    /// a process holds one. A symbolic link there is none a process writes: it is only noted.
    [[nodiscard]] static PartialLocks take(const std::filesystem::path& dir, const std::vector<std::string>& names);
    PartialLocks(PartialLocks&& other) noexcept;
    PartialLocks& operator=(PartialLocks&&) = delete;
    PartialLocks(const PartialLocks&) = delete;
    PartialLocks& operator=(const PartialLocks&) = delete;
    ~PartialLocks();
    /// Also locks `file` itself (a run's manifest, which a --replace removes last), so that a
    /// second caller is refused as busy while the first removes the run. False when it is gone.
    [[nodiscard]] bool lock_file(const std::filesystem::path& file);
    /// Removes the partial files (the links as links) while holding their locks.
    void remove_all();

private:
    PartialLocks() = default;
    std::vector<std::pair<int, std::filesystem::path>> m_held;  ///< descriptor, path
    std::vector<std::filesystem::path> m_links;
    std::vector<int> m_files;  ///< descriptors of lock_file's files
};

/// Writes `text` to DIR/NAME through DIR/.NAME.partial (for whole files such as manifest.json).
void write_file_aside(const std::filesystem::path& dir, std::string_view name, std::string_view text);

/// Writes `text` to DIR/.NAME.partial and syncs it, to be published later.
[[nodiscard]] PartialFile write_synced(const std::filesystem::path& dir, std::string_view name, std::string_view text);

/// Throws OutputPathUnusable when `dir` cannot become a directory (see that class); creates nothing.
void check_output_directory(const std::filesystem::path& dir);

/// Creates `dir` and its parents. Throws OutputPathUnusable when the path cannot be a directory,
/// IoError with the system's reason when creating it fails.
void create_output_directory(const std::filesystem::path& dir);

}  // namespace stringbed::sweeps
