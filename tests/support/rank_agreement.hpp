// One case window run by the fsilab binary on 1, 2 and 3 ranks (3 oversubscribed where the
// machine has fewer cores), and the histories compared row by row (issue 22): every quantity
// column of the 2- and 3-rank runs within the solver tolerance of the 1-rank run, relative to
// the column's largest magnitude over the window, and (unless the window says otherwise, below)
// the same nonlinear and coupling iterations in every step.
//
// Why the solver tolerance and not round-off: the partitions sum the cells' contributions in
// other orders, so the iterations see other round-off and may stop one increment apart; each
// stops once its relative increment is under the tolerance (unified.tolerance, or the coupling
// residual's coupling.convergence.relative_tolerance, both 1e-6 by default), so the states
// may differ by that much and no more. The measured differences are printed beside it.
#pragma once
#include "core/run_record.hpp"
#include "support/interrupted_run.hpp"

#include <algorithm>
#include <cmath>
#include <map>

namespace fsilab::test {

struct RankWindow {
  std::string tag;        ///< the scratch directory's prefix
  std::string arguments;  ///< after "fsilab run", without -o
  std::vector<std::string> quantities;
  /// A partitioned window: its coupling stops once the interface displacement's residual is
  /// under the tolerance, so a step whose residual lands at the threshold may take one more
  /// iteration on another rank count; the quantities then are the interface displacements,
  /// which the criterion bounds (the forces respond to the last correction more steeply).
  bool same_iterations = true;
  double tolerance = 1e-6;
};

/// The run on `ranks` ranks in its own directory; its history by column.
inline std::map<std::string, std::vector<double>> run_on_ranks(const RankWindow& w, int ranks) {
  const fs::path dir = scratch(fmt::format("{}-np{}", w.tag, ranks));
  const std::string command = launcher(ranks) + FSILAB_BINARY + " run " + w.arguments + " -o " + dir.string() + " > " +
                              dir.string() + ".log 2>&1";
  EXPECT_EQ(std::system(command.c_str()), 0) << "see " << dir.string() << ".log";
  EXPECT_EQ(read_json(dir / "summary.json").at("status"), "completed") << "see " << dir.string() << ".log";
  return read_history(dir / "history.csv");
}

inline void expect_ranks_agree(const RankWindow& w) {
  const auto one = run_on_ranks(w, 1);
  ASSERT_FALSE(one.at("step").empty());
  for (int ranks : {2, 3}) {
    const auto many = run_on_ranks(w, ranks);
    ASSERT_EQ(many.at("step").size(), one.at("step").size()) << ranks << " ranks";
    for (const char* iterations : {"nonlinear_iterations", "coupling_iterations"}) {
      if (w.same_iterations) {
        EXPECT_EQ(many.at(iterations), one.at(iterations)) << iterations << " on " << ranks;
      }
    }
    for (const std::string& q : w.quantities) {
      ASSERT_TRUE(one.count(q) && many.count(q)) << "no column " << q;
      const std::vector<double>&a = many.at(q), &b = one.at(q);
      double scale = 0.0, difference = 0.0;
      for (std::size_t i = 0; i < b.size(); ++i) {
        scale = std::max(scale, std::abs(b[i]));
        difference = std::max(difference, std::abs(a[i] - b[i]));
      }
      std::printf("  %s, %d ranks: %-16s largest difference %.2e of its scale %.3e (%.1e)\n", w.tag.c_str(), ranks,
                  q.c_str(), difference, scale, scale > 0.0 ? difference / scale : 0.0);
      EXPECT_GT(scale, 0.0) << q << ": a column that stays zero compares nothing";
      EXPECT_LE(difference, w.tolerance * scale) << q << " on " << ranks << " ranks";
    }
  }
}

}  // namespace fsilab::test
