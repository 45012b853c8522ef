// A signal that ends the program removes its temporary output, even one
// that arrives between the file's creation and its registration
// (io/temporary_file_guard.hpp).

#include <gtest/gtest.h>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "io/temporary_file_guard.hpp"
#include "support/temp_dir.hpp"

namespace steadyturn::test {
namespace {

// In a child process (the handler re-raises the signal, which ends the
// process): the file is created and SIGTERM raised before the guard has
// registered it, the worst moment. Without the signals held the child dies
// there and the file stays; with them the signal waits for the guard.
TEST(TemporaryFileGuard, SignalBetweenCreationAndRegistrationStillRemovesTheFile) {
    const TempDir dir;
    const std::string path = dir.file("out.csv.tmp");
    const pid_t child = ::fork();
    ASSERT_GE(child, 0);
    if (child == 0) {
        const io::TemporaryFileGuard guard([&] {
            std::ofstream(path) << "half a map";
            ::raise(SIGTERM);
            return path;
        });
        ::_exit(0);  // reached only if the signal was lost
    }
    int status = 0;
    ASSERT_EQ(::waitpid(child, &status, 0), child);
    ASSERT_TRUE(WIFSIGNALED(status)) << "the child exited without the signal";
    EXPECT_EQ(WTERMSIG(status), SIGTERM);
    EXPECT_FALSE(std::filesystem::exists(path)) << "the temporary was left behind";
}

}  // namespace
}  // namespace steadyturn::test
