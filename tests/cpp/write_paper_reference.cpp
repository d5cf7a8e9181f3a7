// Writes the paper's two-level reference (paper_reference.hpp) to stdout:
//   vh_write_paper_reference > tests/data/paper_two_level_reference.txt
#include "model_fixture.hpp"
#include "paper_reference.hpp"

int main() {
  const vh::Plant plant(vh::test::virtualHuman(), vh::PlantParameters());
  vh::test::writeReference(vh::test::paperTwoLevelRuns(plant), stdout);
  return 0;
}
