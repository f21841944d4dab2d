// Files written whole or not at all: write to a temporary name beside the target, flush
// it to disk, then rename over the target (rename is atomic on POSIX file systems).
//
// A CommitQueue moves the flush and the rename to a background thread, in the order the
// files were committed: a run's frame, then the run.pvd that lists it, then the log line.
// A growing log is appended to in place (append): whole rows, so a row costs its own
// bytes, not the whole file's.
// The run waits for the disk only when it reuses a temporary name still in the queue or
// when it asks for everything to be done (before a checkpoint, at the end). A process
// killed meanwhile leaves the last committed files as temporaries, never listed in a
// run.pvd that is in place: the series on disk is always whole.
#pragma once

#include <filesystem>
#include <functional>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace sedisph::io {

/// Thrown when a file cannot be written; names the file and the reason.
struct WriteError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

/// Flushes temporaries to disk and renames them over their targets on one background
/// thread, first committed first done. After a failure every later commit is dropped (its
/// temporary removed), so no file is put in place after one that could not be.
class CommitQueue {
  public:
    CommitQueue();
    /// Finishes the queued commits (their errors are lost: call wait() first).
    ~CommitQueue();
    CommitQueue(const CommitQueue&) = delete;
    CommitQueue& operator=(const CommitQueue&) = delete;

    /// Queue "flush tmp, rename it to target". Throws the WriteError of an earlier
    /// commit that failed, once, instead of queueing.
    void commit(const std::filesystem::path& tmp, const std::filesystem::path& target);
    /// Queue "append text to target, flush it": in order with the commits (a target
    /// committed before is in place first). Appends to one target queued back to back
    /// are written and flushed together. A failed or short write is cut back off the
    /// file (whole rows or none) and fails like a commit. Throws as commit().
    void append(const std::filesystem::path& target, std::string text);
    /// Block until tmp is no longer queued (before a temporary name is written again).
    void wait_for(const std::filesystem::path& tmp);
    /// Block until every commit is done; throws the first failure, once.
    void wait();

  private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

/// Call write(tmp_path) to produce the file, then move it into place. On any failure
/// the temporary is removed, the target is left as it was, and WriteError is thrown.
/// A target that is a device, a pipe or a socket (-o /dev/null, -o /dev/stdout) is
/// written into, not replaced; a symbolic link to a file keeps the link and replaces the
/// file.
/// With a queue the flush and rename happen on its thread (a failure there is thrown by
/// a later call of the queue).
void write_atomically(const std::filesystem::path& target,
                      const std::function<void(const std::filesystem::path&)>& write,
                      CommitQueue* queue = nullptr);

/// The same for a text.
void write_text_atomically(const std::filesystem::path& target, const std::string& text,
                           CommitQueue* queue = nullptr);

/// One file of write_all_atomically: write(tmp) produces it under a temporary name.
struct PendingFile {
    std::filesystem::path target;
    std::function<void(const std::filesystem::path&)> write;
};

/// Several files that belong together (a field's .vti and .csv), both or neither: every
/// temporary is written and flushed first, then each is renamed over its target, the
/// earlier version of each kept (a hard link, else a copy) until all are in place. On
/// any failure the targets already replaced get their earlier versions back (or are
/// removed if they had none), the temporaries go, and the error is rethrown (WriteError,
/// or what a writer threw). A crash
/// between two renames leaves some files new and some old, each of them whole.
void write_all_atomically(const std::vector<PendingFile>& files);

} // namespace sedisph::io
