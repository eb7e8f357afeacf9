// Atomic output files: nothing under the final name until commit, an existing file untouched on failure.
#include "io/output_file.hpp"

#include <gtest/gtest.h>

#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

namespace odesim {
namespace {

namespace fs = std::filesystem;

struct OutputFileTest : ::testing::Test {
    fs::path dir =
        fs::temp_directory_path() / fs::path("odesim-output-" + std::to_string(::getpid()) + "-" +
                                             ::testing::UnitTest::GetInstance()->current_test_info()->name());
    void SetUp() override { fs::create_directories(dir); }
    void TearDown() override { fs::remove_all(dir); }
    static std::string read(const fs::path& p) {
        std::ifstream in(p);
        std::stringstream ss;
        ss << in.rdbuf();
        return ss.str();
    }
    std::size_t entries() const {
        return static_cast<std::size_t>(std::distance(fs::directory_iterator(dir), {}));
    }
};

TEST_F(OutputFileTest, NothingUnderTheFinalNameBeforeCommit) {
    const fs::path target = dir / "out.csv";
    {
        OutputFile out(target.string());
        out.write("a,b\n", 4);
        EXPECT_FALSE(fs::exists(target));
        out.commit();
    }
    EXPECT_EQ(read(target), "a,b\n");
    EXPECT_EQ(entries(), 1u); // no temporary left behind
}

TEST_F(OutputFileTest, AbandonedFileLeavesAnExistingOneUntouched) {
    const fs::path target = dir / "out.csv";
    std::ofstream(target) << "old\n";
    {
        OutputFile out(target.string());
        out.write("new\n", 4);
    } // destroyed without commit, as when a run throws
    EXPECT_EQ(read(target), "old\n");
    EXPECT_EQ(entries(), 1u);
}

TEST_F(OutputFileTest, UnwritableFolderIsAnIoError) {
    EXPECT_THROW(OutputFile((dir / "missing" / "out.csv").string()), IoError);
}

TEST_F(OutputFileTest, CommitReplacesAnExistingFile) {
    const fs::path target = dir / "s.json";
    std::ofstream(target) << "old";
    OutputFile out(target.string());
    out.write("{}\n", 3);
    out.commit();
    EXPECT_EQ(read(target), "{}\n");
    EXPECT_EQ(entries(), 1u);
}

TEST_F(OutputFileTest, AFifoIsWrittenInPlaceNotReplaced) {
    const fs::path fifo = dir / "pipe";
    ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
    std::string received;
    std::thread reader([&] { received = read(fifo); });
    {
        OutputFile out(fifo.string());
        out.write("row\n", 4);
        out.commit();
    }
    reader.join();
    EXPECT_EQ(received, "row\n");
    EXPECT_TRUE(fs::is_fifo(fifo)); // a rename over it would have left a regular file
    EXPECT_EQ(entries(), 1u);
}

TEST_F(OutputFileTest, ASymlinkStaysALinkToTheNewFile) {
    const fs::path target = dir / "data.csv";
    const fs::path link = dir / "latest.csv";
    std::ofstream(target) << "old";
    fs::create_symlink(target, link);
    OutputFile out(link.string());
    out.write("new", 3);
    out.commit();
    EXPECT_TRUE(fs::is_symlink(link));
    EXPECT_EQ(read(target), "new");
}

} // namespace
} // namespace odesim
