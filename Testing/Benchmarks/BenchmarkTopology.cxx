// Contour topology: counting and keeping the top 20 candidates of an interspace with 7 and 8
// sibling contours and 1 singular point (181,440 candidates); and 3 singular points
// (9.3 million candidates), where the branch and bound keeps the work small. Peak resident
// memory is reported as a counter: it does not grow with the candidate count.
#include "pvgContourTree.h"
#include "pvgTopologyEnumerator.h"

#include <benchmark/benchmark.h>

#include <sys/resource.h>

#include <cmath>
#include <random>

namespace
{
pvg::SliceGeometry RandomGeometry(int n, unsigned seed)
{
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> u(0.0, 100.0);
  pvg::SliceGeometry g = pvg::SliceGeometry::Neutral(n);
  for (int i = 0; i < n; ++i)
  {
    g.Centroids[i] = { u(random), u(random) };
    g.Areas[i] = 20.0 + u(random);
    g.Radii[i] = std::sqrt(g.Areas[i] / 3.14159);
    for (int j = 0; j < i; ++j)
    {
      g.Gaps[i][j] = g.Gaps[j][i] = 1.0 + u(random) / 10.0;
    }
  }
  return g;
}

double PeakResidentMiB()
{
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return double(usage.ru_maxrss) / 1024.0;
}

void BM_TopologySevenEight(benchmark::State& state)
{
  const int singular = int(state.range(0));
  const auto lower = pvg::ContourTree::FromParents(std::vector<int>(7, -1));
  const auto upper = pvg::ContourTree::FromParents(std::vector<int>(8, -1));
  const auto gl = RandomGeometry(7, 1), gu = RandomGeometry(8, 2);
  pvg::EnumerationOptions options;
  options.SingularPoints = singular;
  options.TopK = 20;
  std::uint64_t count = 0;
  for (auto _ : state)
  {
    const auto result = pvg::EnumerateInterspace(lower, upper, gl, gu, options);
    count = result.Count;
    benchmark::DoNotOptimize(result.Top.data());
  }
  state.counters["candidates"] = double(count);
  state.counters["peak_rss_MiB"] = PeakResidentMiB();
}
}

BENCHMARK(BM_TopologySevenEight)->Arg(1)->Arg(3)->Unit(benchmark::kMillisecond);
