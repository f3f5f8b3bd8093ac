#include "tfadAtomicFile.h"

#include "tfadTestFolder.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

namespace fs = std::filesystem;

namespace
{
std::string
Contents(const fs::path & path)
{
  std::ifstream      in(path);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}
} // namespace

TEST(AtomicFile, CommitReplacesTheFinalFile)
{
  const fs::path target = tfad::test::FreshTestFolder() / "volume.nii.gz";
  std::ofstream(target) << "old";
  {
    tfad::AtomicFile file(target.string());
    EXPECT_NE(file.TemporaryPath(), target.string());
    EXPECT_EQ(fs::path(file.TemporaryPath()).parent_path(), target.parent_path());
    EXPECT_EQ(file.TemporaryPath().substr(file.TemporaryPath().size() - 7), ".nii.gz");
    std::ofstream(file.TemporaryPath()) << "new";
    EXPECT_EQ(Contents(target), "old");
    file.Commit();
  }
  EXPECT_EQ(Contents(target), "new");
  EXPECT_EQ(std::distance(fs::directory_iterator(target.parent_path()), fs::directory_iterator()), 1);
}

TEST(AtomicFile, ANewOutputThatAnotherProgramMadeMeanwhileIsNotReplaced)
{
  const fs::path folder = tfad::test::FreshTestFolder();
  for (const bool asFolder : { false, true })
  {
    const fs::path   target = folder / (asFolder ? "series" : "x.tfad");
    tfad::AtomicFile mine(target.string());
    if (asFolder)
    {
      fs::create_directory(mine.TemporaryPath());
      std::ofstream(fs::path(mine.TemporaryPath()) / "IM1.dcm") << "mine";
      fs::create_directory(target);
      std::ofstream(target / "IM1.dcm") << "theirs";
    }
    else
    {
      std::ofstream(mine.TemporaryPath()) << "mine";
      std::ofstream(target) << "theirs"; // the other writer finished first
    }
    try
    {
      mine.Commit();
      ADD_FAILURE() << "replaced " << target;
    }
    catch (const std::runtime_error & e)
    {
      EXPECT_EQ(std::string(e.what()), target.string() + ": appeared while this output was written (another program "
                                                          "writing it?); neither replaces the other");
    }
    EXPECT_EQ(Contents(asFolder ? target / "IM1.dcm" : target), "theirs");
  }
  // Both temporaries are gone with their AtomicFiles.
  EXPECT_EQ(std::distance(fs::directory_iterator(folder), fs::directory_iterator()), 2);
}

TEST(AtomicFile, AbandonedWriteLeavesNothingAndKeepsTheOldFile)
{
  const fs::path folder = tfad::test::FreshTestFolder();
  const fs::path target = folder / "volume.tfad";
  std::ofstream(target) << "old";
  {
    tfad::AtomicFile file(target.string());
    std::ofstream(file.TemporaryPath()) << "half";
  }
  EXPECT_EQ(Contents(target), "old");
  EXPECT_EQ(std::distance(fs::directory_iterator(folder), fs::directory_iterator()), 1);
  {
    tfad::AtomicFile file((folder / "fresh.tfad").string());
    std::ofstream(file.TemporaryPath()) << "half";
  }
  EXPECT_FALSE(fs::exists(folder / "fresh.tfad"));
}

TEST(AtomicFile, CommitWithoutDataIsAnError)
{
  tfad::AtomicFile file((tfad::test::FreshTestFolder() / "empty.nrrd").string());
  EXPECT_THROW(file.Commit(), std::runtime_error);
}

TEST(AtomicFile, TemporariesOfKilledRunsAreRemovedAndLiveOnesKept)
{
  const fs::path folder = tfad::test::FreshTestFolder();
  // No process has pid 2^22 + 1 (above Linux's pid_max limit); pid 1 always runs.
  const fs::path stale = folder / ".volume.part4194305-0.nii.gz";
  const fs::path live = folder / ".volume.part1-0.nii.gz";
  const fs::path other = folder / ".other.part4194305-0.nii.gz";
  for (const fs::path & path : { stale, live, other })
  {
    std::ofstream(path) << "half";
  }
  fs::create_directory(folder / ".series.part4194305-3");
  std::ofstream(folder / ".series.part4194305-3" / "IM00001.dcm") << "half";
  {
    tfad::AtomicFile file((folder / "volume.nii.gz").string());
    tfad::AtomicFile series((folder / "series").string());
  }
  EXPECT_FALSE(fs::exists(stale));
  EXPECT_FALSE(fs::exists(folder / ".series.part4194305-3"));
  EXPECT_TRUE(fs::exists(live));
  EXPECT_TRUE(fs::exists(other));
}

TEST(AtomicFile, AFolderAppearsWithAllItsFilesOrNotAtAll)
{
  const fs::path folder = tfad::test::FreshTestFolder();
  {
    tfad::AtomicFile series((folder / "series").string());
    fs::create_directory(series.TemporaryPath());
    std::ofstream(fs::path(series.TemporaryPath()) / "IM00001.dcm") << "slice";
    EXPECT_FALSE(fs::exists(folder / "series"));
  }
  EXPECT_EQ(std::distance(fs::directory_iterator(folder), fs::directory_iterator()), 0);
  {
    tfad::AtomicFile series((folder / "series").string());
    fs::create_directory(series.TemporaryPath());
    std::ofstream(fs::path(series.TemporaryPath()) / "IM00001.dcm") << "slice";
    series.Commit();
  }
  EXPECT_EQ(Contents(folder / "series" / "IM00001.dcm"), "slice");
  EXPECT_EQ(std::distance(fs::directory_iterator(folder), fs::directory_iterator()), 1);
}
