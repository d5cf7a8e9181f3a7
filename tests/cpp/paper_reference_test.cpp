// What N priority levels and orientation potentials must not change: with the paper's two
// levels and translation only (the default task levels), the controller gives S1-S3 exactly as
// before they existed. tests/data/paper_two_level_reference.txt holds those results
// (paper_reference.hpp).
#include <fstream>
#include <sstream>

#include "model_fixture.hpp"
#include "paper_reference.hpp"

namespace vh::test {
namespace {

std::vector<ReferenceRun> readReference(const std::string& path) {
  std::ifstream in(path);
  std::vector<ReferenceRun> runs;
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream fields(line);
    if (line.rfind("run ", 0) == 0) {
      std::string word, scenario, kind, hash;
      ReferenceRun run;
      fields >> word >> scenario >> kind >> run.rows >> hash;
      run.name = scenario + " " + kind;
      run.hash = std::stoull(hash, nullptr, 16);
      runs.push_back(run);
    } else if (!runs.empty()) {
      std::vector<double> sample;
      double x;
      while (fields >> x) sample.push_back(x);
      runs.back().samples.push_back(sample);
    }
  }
  return runs;
}

TEST(PaperReference, TwoLevelsTranslationOnlyReproduceTheResultsBeforeLevelsBitForBit) {
  const std::vector<ReferenceRun> expected =
      readReference(VH_TEST_DATA_DIR "/paper_two_level_reference.txt");
  ASSERT_EQ(expected.size(), 6u) << "reference file unreadable";
  const Plant plant(virtualHuman(), PlantParameters());
  const std::vector<ReferenceRun> now = paperTwoLevelRuns(plant);
  ASSERT_EQ(now.size(), expected.size());
  for (std::size_t r = 0; r < now.size(); ++r) {
    SCOPED_TRACE(now[r].name);
    EXPECT_EQ(now[r].name, expected[r].name);
    ASSERT_EQ(now[r].rows, expected[r].rows);
    ASSERT_EQ(now[r].samples.size(), expected[r].samples.size());
    // The samples first, so that a mismatch says where (17 digits read back exactly).
    for (std::size_t i = 0; i < now[r].samples.size(); ++i)
      for (std::size_t j = 0; j < now[r].samples[i].size(); ++j)
        ASSERT_EQ(now[r].samples[i][j], expected[r].samples[i][j])
            << "sample " << i << " (t = " << now[r].samples[i][0] << "), figure " << j;
    EXPECT_EQ(now[r].hash, expected[r].hash) << "some control instant differs in its bits";
  }
}

}  // namespace
}  // namespace vh::test
