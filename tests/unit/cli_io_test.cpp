// cli/io.hpp: how a written file names another (a script's skeleton line, an
// AMC's header), and atomic writes that name the file asked for.
#include "cli/io.hpp"

#include <gtest/gtest.h>

#include <filesystem>

namespace {

namespace fs = std::filesystem;
using hal::cli::path_reference;

const std::string root = "/hal-test-no-such-folder";  // absent: the paths are compared lexically

TEST(PathReference, RelativeWhenTheFilesShareAFolderBelowTheRoot) {
    EXPECT_EQ(path_reference(root + "/a/x/y.bvh", root + "/a/b/c"), "../../x/y.bvh");
    EXPECT_EQ(path_reference(root + "/a/b/c/s.bvh", root + "/a/b/c"), "s.bvh");
    EXPECT_EQ(path_reference(root + "/a/b/c/d/s.bvh", root + "/a/b/c/"), "d/s.bvh");
}

TEST(PathReference, AbsoluteWhenTheRelativePathWouldClimbToTheRoot) {
    // from /ROOT/a/b/c the relative path to /elsewhere/y.bvh is ../../../../elsewhere/y.bvh
    EXPECT_EQ(path_reference("/hal-test-elsewhere/y.bvh", root + "/a/b/c"), "/hal-test-elsewhere/y.bvh");
    EXPECT_EQ(path_reference("/y.bvh", root), "/y.bvh");
}

TEST(PathReference, TheCurrentFolderWhenNoneIsGiven) {
    EXPECT_EQ(path_reference("x/../y.bvh", ""), "y.bvh");
    const fs::path here = fs::current_path();
    EXPECT_EQ(path_reference((here / "z.bvh").string(), ""), "z.bvh");
}

TEST(WriteFileAtomically, AnErrorNamesTheFileAskedForNotTheTemporary) {
    std::string error;
    EXPECT_FALSE(hal::cli::write_file_atomically(root + "/x.bvh", "text", error));
    EXPECT_EQ(error, "cannot write '" + root + "/x.bvh': No such file or directory");
}

}  // namespace
