// Output files are written whole or not at all (io/output_file.hpp).

#include <gtest/gtest.h>

#include <filesystem>
#include <stdexcept>

#include "io/output_file.hpp"
#include "support/files.hpp"
#include "support/temp_dir.hpp"

namespace steadyturn::test {
namespace {

TEST(OutputFile, WritesTheWholeFile) {
    const TempDir dir;
    const std::string path = dir.file("out.csv");
    io::write_output(path, [](std::ostream& out) { out << "a,b\n1,2\n"; });
    EXPECT_EQ(read_text(path), "a,b\n1,2\n");
    EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir.path()), {}), 1);
}

TEST(OutputFile, FailureKeepsThePreviousFileAndLeavesNoTemporary) {
    const TempDir dir;
    const std::string path = dir.write("out.csv", "old\n");
    EXPECT_THROW(io::write_output(path,
                                  [](std::ostream& out) {
                                      out << "half";
                                      throw std::runtime_error("computation failed");
                                  }),
                 std::runtime_error);
    EXPECT_EQ(read_text(path), "old\n");
    EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir.path()), {}), 1);
}

TEST(OutputFile, UnwritableFolderIsAnError) {
    const TempDir dir;
    try {
        io::write_output(dir.file("absent/out.csv"), [](std::ostream& out) { out << "x"; });
        ADD_FAILURE() << "no error";
    } catch (const std::runtime_error& e) {
        EXPECT_EQ(std::string(e.what()), "cannot write '" + dir.file("absent/out.csv") + "': No such file or directory");
    }
}

}  // namespace
}  // namespace steadyturn::test
