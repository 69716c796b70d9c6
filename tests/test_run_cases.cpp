// The pipeline end to end through the command line: each verification case runs, completes,
// and records its quantities; a finer level lowers the error at the element's rate; two
// ranks give the same result; the fields it writes read back in h5py.
#include "support/json_file.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

const fs::path kOut = FSILAB_TEST_OUTPUT_DIR;

json run(const std::string& args, const std::string& name, const std::string& launcher = "") {
  const fs::path dir = kOut / name;
  fs::remove_all(dir);
  const std::string command = launcher + " " + FSILAB_BINARY + " run " + args + " -o " + dir.string() + " > " +
                              (kOut / (name + ".log")).string() + " 2>&1";
  fs::create_directories(kOut);
  const int status = std::system(command.c_str());
  EXPECT_EQ(status, 0) << command;
  return fsilab::test::read_json(dir / "summary.json");
}

double l2(const json& summary) { return summary["quantities"]["l2_error"]["relative"].get<double>(); }

}  // namespace

TEST(RunCases, EveryVerificationCaseCompletes) {
  for (const std::string name : {"poisson-2d", "poisson-3d", "elasticity-2d", "elasticity-3d"}) {
    const json s = run("verification/" + name, name);
    EXPECT_EQ(s["status"], "completed") << name;
    EXPECT_LT(l2(s), 0.1) << name;  // coarse level-0 meshes; rates are checked elsewhere
    EXPECT_GT(s["mesh"]["cells"].get<long>(), 0);
    EXPECT_TRUE(s["cost"]["phases"].contains("assembly"));
    EXPECT_TRUE(fs::exists(kOut / name / "history.csv"));
  }
}

TEST(RunCases, LevelAndDegreeOverridesChangeTheErrorAtTheExpectedRate) {
  const double e0 = l2(run("verification/poisson-2d --set fem.degree=2", "p2-level0"));
  const double e1 = l2(run("verification/poisson-2d --set fem.degree=2 --level 1", "p2-level1"));
  EXPECT_NEAR(std::log2(e0 / e1), 3.0, 0.25);
}

TEST(RunCases, TwoRanksGiveTheSameResult) {
  // This test process is itself an MPI singleton: mpirun must not inherit its environment.
  const std::string mpirun =
      "env -i PATH=/usr/bin:/bin HOME=/root " + std::string(MPIEXEC) + " --allow-run-as-root --oversubscribe -np 2";
  const json one = run("verification/elasticity-2d", "np1");
  const json two = run("verification/elasticity-2d", "np2", mpirun);
  EXPECT_EQ(two["mpi_ranks"], 2);
  EXPECT_NEAR(l2(one), l2(two), 1e-10 * l2(one));
  EXPECT_NEAR(one["quantities"]["u_centre"]["value"].get<double>(),
              two["quantities"]["u_centre"]["value"].get<double>(), 1e-10);
}

TEST(RunCases, FieldsReadBackWithH5py) {
  run("verification/poisson-2d", "fields");
  const std::string script = std::string(FSILAB_SOURCE_DIR) + "/tests/support/read_xdmf.py";
  const fs::path xdmf = kOut / "fields" / "fields.xdmf", dump = kOut / "fields.json";
  ASSERT_EQ(std::system(("/usr/bin/python3 " + script + " " + xdmf.string() + " > " + dump.string()).c_str()), 0);
  std::ifstream in(dump);
  const json data = json::parse(in);
  const json& step = data["grids"]["mesh"][0];
  const auto vertices = step["geometry"]["shape"][0].get<long>();
  EXPECT_EQ(step["attributes"]["u"]["shape"][0].get<long>(), vertices);
  // the discrete solution is within a few percent of the exact one at every vertex
  const auto& u = step["attributes"]["u"]["values"];
  const auto& exact = step["attributes"]["u_exact"]["values"];
  double worst = 0.0;
  for (std::size_t i = 0; i < u.size(); ++i)
    worst = std::max(worst, std::abs(u[i].get<double>() - exact[i].get<double>()));
  EXPECT_LT(worst, 0.05);
}
