// borg/select/file_storage.hpp - selection stats in a file (POSIX), written
// atomically: a temporary beside it, flushed, then renamed over it.
#pragma once

#include <cerrno>
#include <cstddef>
#include <cstdio>
#include <string_view>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include "borg/select/persistence.hpp"

namespace borg::select {

class file_storage {
public:
    /// `path` must stay valid while the storage is used.
    explicit file_storage(const char* path) noexcept : path_(path) {}
    file_storage(const file_storage&) = delete;
    file_storage& operator=(const file_storage&) = delete;
    ~file_storage() {
        abort();
        close();
    }

    // ------------------------------------------------------------ writing
    bool begin() noexcept {
        abort();
        if (std::snprintf(temp_, sizeof temp_, "%s.tmp.%ld", path_, static_cast<long>(::getpid())) >=
            static_cast<int>(sizeof temp_))
            return false;
        wfd_ = ::open(temp_, O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
        return wfd_ >= 0;
    }
    bool write(std::string_view s) noexcept {
        while (!s.empty()) {
            const ssize_t n = ::write(wfd_, s.data(), s.size());
            if (n < 0) {
                if (errno == EINTR) continue;
                return false;
            }
            s.remove_prefix(static_cast<std::size_t>(n));
        }
        return true;
    }
    bool commit() noexcept {
        if (wfd_ < 0) return false;
        const bool ok = ::fsync(wfd_) == 0;
        const bool closed = ::close(wfd_) == 0;
        wfd_ = -1;
        if (!ok || !closed || std::rename(temp_, path_) != 0) {
            std::remove(temp_);
            return false;
        }
        return true;
    }
    void abort() noexcept {
        if (wfd_ >= 0) {
            ::close(wfd_);
            wfd_ = -1;
            std::remove(temp_);
        }
    }

    // ------------------------------------------------------------ reading
    storage_status open() noexcept {
        close();
        // O_NONBLOCK: a FIFO at `path` must not block the open; only a regular file is read
        rfd_ = ::open(path_, O_RDONLY | O_CLOEXEC | O_NONBLOCK);
        if (rfd_ < 0) return errno == ENOENT ? storage_status::missing : storage_status::error;
        struct stat st {};
        if (::fstat(rfd_, &st) != 0 || !S_ISREG(st.st_mode)) {
            close();
            return storage_status::error;
        }
        return storage_status::ok;
    }
    long read(char* buf, std::size_t n) noexcept {
        for (;;) {
            const ssize_t got = ::read(rfd_, buf, n);
            if (got < 0 && errno == EINTR) continue;
            return static_cast<long>(got);
        }
    }
    void close() noexcept {
        if (rfd_ >= 0) {
            ::close(rfd_);
            rfd_ = -1;
        }
    }

    [[nodiscard]] const char* path() const noexcept { return path_; }

private:
    const char* path_;
    char temp_[4096]{};
    int wfd_ = -1;
    int rfd_ = -1;
};

}  // namespace borg::select

namespace borg {

/// Saves what every selector of `table` (an executive) learned to `path`, atomically.
template <class Table>
bool save(const Table& table, const char* path) noexcept {
    select::file_storage f(path);
    return select::save_stats(table, f);
}

/// Loads stats from `path` into `table`'s selectors; a missing file means
/// priors, a bad one is reported in the result and leaves priors.
template <class Table>
select::load_report load(Table& table, const char* path) noexcept {
    select::file_storage f(path);
    return select::load_stats(table, f, path);
}

}  // namespace borg
