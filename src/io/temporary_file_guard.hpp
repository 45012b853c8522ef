#pragma once
// Removes a temporary output file when SIGINT, SIGTERM or SIGHUP ends the
// process (Ctrl-C during a 2 GB write must not leave 2 GB behind). A signal
// handler can only reach files through process-wide state, so this is the
// one registry of the program: a few fixed slots, filled and emptied by the
// guards below, read by the handler with async-signal-safe calls only
// (unlink, sigaction, raise). After removing the files the handler restores
// the default action and re-raises the signal, so the exit status still
// says which signal ended the run. A signal ignored when the program
// started (e.g. SIGINT of a background job) stays ignored.

#include <functional>
#include <string>

namespace steadyturn::io {

class TemporaryFileGuard {
public:
    // Creates the file with `create` (which returns its path) and registers
    // it for removal on a signal (the first guard installs the handlers),
    // with the signals held in between: one that arrived after the file
    // exists but before it is registered would leave it behind, so it waits
    // and is handled, file removed, once the guard is armed. With every slot
    // taken the file is simply not registered.
    explicit TemporaryFileGuard(const std::function<std::string()>& create);
    // Unregisters: the owner has renamed or removed the file itself.
    ~TemporaryFileGuard();
    TemporaryFileGuard(const TemporaryFileGuard&) = delete;
    TemporaryFileGuard& operator=(const TemporaryFileGuard&) = delete;

    const std::string& path() const { return path_; }

private:
    int slot_ = -1;
    std::string path_;
};

}  // namespace steadyturn::io
