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

TEST(WriteFileAtomically, PiecesAreWrittenInOrder) {
    const fs::path path = fs::temp_directory_path() / "hal_cli_io_test_pieces.txt";
    std::string error;
    ASSERT_TRUE(hal::cli::write_file_atomically(
        path.string(),
        [](const hal::cli::TextPieces& put) {
            put("one ");
            put("");
            put("two");
        },
        error))
        << error;
    std::string text;
    ASSERT_TRUE(hal::cli::read_file(path.string(), error).has_value());
    EXPECT_EQ(*hal::cli::read_file(path.string(), error), "one two");
    EXPECT_FALSE(fs::exists(path.string() + ".hal-tmp"));
    fs::remove(path);
}

TEST(ReadMapped, AFileAsItsBytesWithItsLines) {
    const fs::path path = fs::temp_directory_path() / "hal_cli_io_test_mapped.bvh";
    std::string error;
    const std::string text = "HIERARCHY\r\nROOT a\n{\n";
    ASSERT_TRUE(hal::cli::write_file_atomically(path.string(), text, error));
    std::optional<hal::SourceFile> mapped = hal::cli::read_mapped(path.string(), error);
    ASSERT_TRUE(mapped) << error;
    EXPECT_EQ(mapped->text(), text);
    EXPECT_EQ(mapped->path(), path.string());
    EXPECT_EQ(mapped->line_count(), 4u);
    EXPECT_EQ(mapped->line_text(2), "ROOT a");
    hal::SourceFile copy = *mapped;  // copies share the bytes
    mapped.reset();
    EXPECT_EQ(copy.text(), text);
    fs::remove(path);
}

TEST(ReadMapped, EmptyFilesMissingFilesAndFolders) {
    const fs::path path = fs::temp_directory_path() / "hal_cli_io_test_empty.bvh";
    std::string error;
    ASSERT_TRUE(hal::cli::write_file_atomically(path.string(), "", error));
    std::optional<hal::SourceFile> empty = hal::cli::read_mapped(path.string(), error);
    ASSERT_TRUE(empty);
    EXPECT_EQ(empty->text(), "");
    EXPECT_EQ(empty->line_count(), 1u);
    fs::remove(path);
    EXPECT_FALSE(hal::cli::read_mapped(root + "/x.bvh", error));
    EXPECT_EQ(error, "cannot read '" + root + "/x.bvh': No such file or directory");
    const std::string folder = fs::temp_directory_path().string();
    EXPECT_FALSE(hal::cli::read_mapped(folder, error));
    EXPECT_EQ(error, "cannot read '" + folder + "': is a directory");
}

}  // namespace
