// ridgeline-isolation-bench: what decoding uploads in a child process
// (server/isolated_decode.h) costs over DecodeDracoMesh in process, on a
// tetrahedron (the bare spawn + pipe round trip) and the cad 0.25M / 1M
// meshes of ridgeline-bench (the two pipe copies of the arrays on top).
// Wall and CPU, the child's CPU included (RUSAGE_CHILDREN), medians of
// --reps runs, each mesh's two ways interleaved so machine load hits both.
//   ridgeline-isolation-bench [--reps=N]   (default 9)
#include <sys/resource.h>

#include <cstdio>
#include <functional>
#include <string>
#include <vector>

#include "absl/strings/match.h"
#include "absl/strings/numbers.h"
#include "absl/time/clock.h"
#include "proto/draco_codec.h"
#include "server/isolated_decode.h"
#include "tests/benchmarks/bench_util.h"
#include "tests/fixtures/analytic_fixtures.h"

namespace ridgeline {
namespace {

double CpuSeconds() {
  double total = 0;
  for (const int who : {RUSAGE_SELF, RUSAGE_CHILDREN}) {
    rusage usage;
    getrusage(who, &usage);
    total += usage.ru_utime.tv_sec + usage.ru_stime.tv_sec +
             1e-6 * (usage.ru_utime.tv_usec + usage.ru_stime.tv_usec);
  }
  return total;
}

struct Timing {
  std::vector<double> wall, cpu;
};

void Time(const std::function<void()>& body, Timing* timing) {
  const double cpu = CpuSeconds();
  const absl::Time start = absl::Now();
  body();
  timing->wall.push_back(absl::ToDoubleSeconds(absl::Now() - start));
  timing->cpu.push_back(CpuSeconds() - cpu);
}

void Row(const char* name, const MeshArrays& mesh, int reps) {
  const std::string encoded =
      OrDie(EncodeDracoMesh(mesh, DracoEncodeOptions()), "encode");
  IsolatedDecodeOptions options;
  options.decoder_path = RIDGELINE_DRACO_DECODER;
  options.max_vertices = int64_t{1} << 31;
  options.max_faces = int64_t{1} << 31;
  Timing here, there;
  for (int r = 0; r < reps; ++r) {
    Time([&] { OrDie(DecodeDracoMesh(encoded), "in process"); }, &here);
    Time([&] { OrDie(DecodeDracoMeshIsolated(encoded, options), "child"); },
         &there);
  }
  const double dw = Median(there.wall) - Median(here.wall);
  const double dc = Median(there.cpu) - Median(here.cpu);
  std::printf(
      "%-16s %9zu %10s %10s %10s %10s %9s %9s\n", name, mesh.triangles.size(),
      FormatMs(Median(here.wall)).c_str(), FormatMs(Median(there.wall)).c_str(),
      FormatMs(Median(here.cpu)).c_str(), FormatMs(Median(there.cpu)).c_str(),
      absl::StrFormat("%+.1f", 1e3 * dw).c_str(),
      absl::StrFormat("%+.1f", 1e3 * dc).c_str());
}

}  // namespace
}  // namespace ridgeline

int main(int argc, char** argv) {
  int reps = 9;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (!absl::StartsWith(arg, "--reps=") ||
        !absl::SimpleAtoi(arg.substr(7), &reps) || reps < 1) {
      std::fprintf(stderr, "usage: %s [--reps=N]\n", argv[0]);
      return 2;
    }
  }
  using ridgeline::BoxWithCylinder;
  ridgeline::MeshArrays tetra;
  tetra.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  tetra.triangles = {{0, 2, 1}, {0, 1, 3}, {1, 2, 3}, {0, 3, 2}};
  std::printf("%-16s %9s %10s %10s %10s %10s %9s %9s\n", "mesh", "faces",
              "wall ms", "child", "cpu ms", "child", "+wall", "+cpu");
  ridgeline::Row("tetrahedron", tetra, 4 * reps);
  ridgeline::Row("cad 0.25M", BoxWithCylinder(408).mesh, reps);
  ridgeline::Row("cad 1M", BoxWithCylinder(816).mesh, reps);
  return 0;
}
