// ridgeline-file-bench: the path from a file on disk, timed as a batch user
// meets it. Every figure is the median of several repetitions; ratios are
// against baselines measured in the same run.
//
// Meshes: the CAD-like BoxWithCylinder at 1M triangles as generated (rows
// and columns in order), the same with its vertices and faces randomly
// renumbered ("shuffled": what an unknown exporter may do, and the worst
// case for locality), and a 1.5M-triangle one shuffled and written as OBJ
// (%.17g coordinates, as exact as the doubles), like the large CAD file a
// mesher writes.
//
// Columns:
//   read      ReadMeshFile of the OBJ (and its rate in MB/s).
//   intake    BuildIntakeMesh; `x ordered` divides by the ordered 1M row.
//   measures  ComputeMeasures on the intake mesh.
//   detect    DetectFeatures minus its intake stage.
//   process   the whole `ridgeline detect --local FILE -o OUT.json`
//             process (exec to exit), and its peak RSS.
//   --baseline=PATH also times another ridgeline binary (an older build) on
//   the same file; --cgal=PATH a program run as `PATH FILE` (for instance
//   a CGAL detect_sharp_edges tool built outside this repository, whose
//   license differs), reported as process / that time.
//
// Usage: ridgeline-file-bench [--reps=N] [--dir=DIR] [--baseline=PATH]
//                             [--cgal=PATH]

#include <fcntl.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <numeric>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include "absl/strings/match.h"
#include "absl/strings/numbers.h"
#include "absl/strings/str_format.h"
#include "absl/time/clock.h"
#include "absl/time/time.h"
#include "core/detect.h"
#include "core/detect_options.h"
#include "core/measures.h"
#include "core/mesh_file_reader.h"
#include "core/mesh_intake.h"
#include "server/malloc_policy.h"
#include "tests/benchmarks/bench_util.h"
#include "tests/fixtures/analytic_fixtures.h"

extern char** environ;

namespace ridgeline {
namespace {

void WriteObj(const MeshArrays& mesh, const std::string& path) {
  FILE* f = std::fopen(path.c_str(), "w");
  if (f == nullptr) {
    std::fprintf(stderr, "cannot write %s\n", path.c_str());
    std::exit(1);
  }
  std::fprintf(f, "# BoxWithCylinder, shuffled\n");
  for (const auto& p : mesh.positions)
    std::fprintf(f, "v %.17g %.17g %.17g\n", p[0], p[1], p[2]);
  for (const auto& t : mesh.triangles) {
    std::fprintf(f, "f %u %u %u\n", t[0] + 1, t[1] + 1, t[2] + 1);
  }
  std::fclose(f);
}

struct ProcessRun {
  double seconds = 0;
  double cpu = 0;  // User + system seconds of the child, all its threads.
  double peak_mb = 0;
};

// Runs argv to completion; wall time and peak RSS. Output to /dev/null.
ProcessRun RunProcess(const std::vector<std::string>& args) {
  std::vector<char*> argv;
  for (const std::string& a : args)
    argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&actions, 2, "/dev/null", O_WRONLY, 0);
  const absl::Time start = absl::Now();
  pid_t pid;
  ProcessRun run;
  if (posix_spawn(&pid, argv[0], &actions, nullptr, argv.data(), environ) !=
      0) {
    std::fprintf(stderr, "cannot run %s\n", argv[0]);
    std::exit(1);
  }
  int status = 0;
  rusage usage;
  wait4(pid, &status, 0, &usage);
  run.seconds = absl::ToDoubleSeconds(absl::Now() - start);
  run.peak_mb = static_cast<double>(usage.ru_maxrss) / 1024.0;
  run.cpu = CpuSeconds(usage);
  posix_spawn_file_actions_destroy(&actions);
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    std::fprintf(stderr, "%s failed (status %d)\n", argv[0], status);
    std::exit(1);
  }
  return run;
}

struct Row {
  std::string name;
  size_t faces = 0;
  double read = 0, megabytes = 0, intake = 0, measures = 0, detect = 0;
  double read_cpu = 0, intake_cpu = 0, measures_cpu = 0;
  ProcessRun process, baseline, cgal;
};

void TimeArrays(const MeshArrays& arrays, int reps, Row& row) {
  row.faces = arrays.triangles.size();
  std::vector<double> intake, measures, detect, intake_cpu, measures_cpu;
  for (int r = 0; r < reps; ++r) {
    absl::StatusOr<IntakeMesh> built;
    absl::Time start = absl::Now();
    double cpu = ProcessCpuSeconds();
    built = BuildIntakeMesh(arrays);
    intake.push_back(absl::ToDoubleSeconds(absl::Now() - start));
    intake_cpu.push_back(ProcessCpuSeconds() - cpu);
    if (!built.ok()) OrDie(std::move(built), "intake");
    start = absl::Now();
    cpu = ProcessCpuSeconds();
    OrDie(ComputeMeasures(built->mesh, built->non_manifold_edge,
                          built->normal_source_face),
          "measures");
    measures.push_back(absl::ToDoubleSeconds(absl::Now() - start));
    measures_cpu.push_back(ProcessCpuSeconds() - cpu);
    const DetectionResult result =
        OrDie(DetectFeatures(arrays, DetectOptions{}, {}), "detect");
    double seconds = 0;
    for (const StageTiming& t : result.timings) {
      if (t.stage != "intake") seconds += t.seconds;
    }
    detect.push_back(seconds);
  }
  row.intake = Median(intake);
  row.measures = Median(measures);
  row.intake_cpu = Median(intake_cpu);
  row.measures_cpu = Median(measures_cpu);
  row.detect = Median(detect);
}

ProcessRun MedianRun(const std::vector<std::string>& args, int reps) {
  std::vector<double> seconds, cpu, peak;
  for (int r = 0; r < reps; ++r) {
    const ProcessRun run = RunProcess(args);
    seconds.push_back(run.seconds);
    cpu.push_back(run.cpu);
    peak.push_back(run.peak_mb);
  }
  return {Median(seconds), Median(cpu), Median(peak)};
}

struct Flags {
  int reps = 3;
  std::string dir = "/tmp";
  std::string baseline;
  std::string cgal;
};

void TimeFile(const std::string& path, const Flags& flags, Row& row) {
  std::vector<double> read, read_cpu;
  MeshArrays arrays;
  for (int r = 0; r < flags.reps; ++r) {
    arrays = MeshArrays{};
    const absl::Time start = absl::Now();
    const double cpu = ProcessCpuSeconds();
    arrays = OrDie(ReadMeshFile(path), "read");
    read.push_back(absl::ToDoubleSeconds(absl::Now() - start));
    read_cpu.push_back(ProcessCpuSeconds() - cpu);
  }
  row.read = Median(read);
  row.read_cpu = Median(read_cpu);
  FILE* f = std::fopen(path.c_str(), "rb");
  std::fseek(f, 0, SEEK_END);
  row.megabytes = static_cast<double>(std::ftell(f)) / 1e6;
  std::fclose(f);
  TimeArrays(arrays, flags.reps, row);
  const std::string out = path + ".features.json";
  row.process = MedianRun({RIDGELINE_CLI, "detect", "--local", path, "-o", out},
                          flags.reps);
  if (!flags.baseline.empty()) {
    row.baseline = MedianRun(
        {flags.baseline, "detect", "--local", path, "-o", out + ".base"},
        flags.reps);
  }
  if (!flags.cgal.empty()) row.cgal = MedianRun({flags.cgal, path}, flags.reps);
}

std::string Ms(double seconds) {
  return seconds > 0 ? absl::StrFormat("%.0f", 1e3 * seconds) : "-";
}
std::string Ratio(double a, double b) {
  return a > 0 && b > 0 ? absl::StrFormat("%.2f", a / b) : "-";
}

int Run(const Flags& flags) {
  std::vector<Row> rows(3);
  const MeshArrays one = BoxWithCylinder(816).mesh;
  rows[0].name = "cad 1M (generated order)";
  std::fprintf(stderr, "timing %s...\n", rows[0].name.c_str());
  TimeArrays(one, flags.reps, rows[0]);
  rows[1].name = "cad 1M shuffled";
  std::fprintf(stderr, "timing %s...\n", rows[1].name.c_str());
  TimeArrays(Shuffled(one, 1), flags.reps, rows[1]);
  rows[2].name = "cad 1.5M OBJ shuffled";
  const std::string path = flags.dir + "/ridgeline-file-bench-cad1.5M.obj";
  std::fprintf(stderr, "writing %s...\n", path.c_str());
  WriteObj(Shuffled(BoxWithCylinder(1000).mesh, 2), path);
  std::fprintf(stderr, "timing %s...\n", rows[2].name.c_str());
  TimeFile(path, flags, rows[2]);

  std::printf("\nridgeline-file-bench: median of %d runs; ms unless said\n\n",
              flags.reps);
  std::printf(
      "| mesh | triangles | read | MB/s | intake | x ordered | measures | "
      "detect "
      "| process | peak MB | baseline | cgal | process/cgal |\n"
      "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n");
  for (const Row& r : rows) {
    std::printf(
        "| %s | %zu | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s |\n",
        r.name.c_str(), r.faces, Ms(r.read).c_str(),
        r.read > 0 ? absl::StrFormat("%.0f", r.megabytes / r.read).c_str()
                   : "-",
        Ms(r.intake).c_str(),
        Ratio(r.intake / static_cast<double>(r.faces),
              rows[0].intake / static_cast<double>(rows[0].faces))
            .c_str(),
        Ms(r.measures).c_str(), Ms(r.detect).c_str(),
        Ms(r.process.seconds).c_str(),
        r.process.peak_mb > 0
            ? absl::StrFormat("%.0f", r.process.peak_mb).c_str()
            : "-",
        Ms(r.baseline.seconds).c_str(), Ms(r.cgal.seconds).c_str(),
        Ratio(r.process.seconds, r.cgal.seconds).c_str());
  }
  std::printf(
      "\nthe same in CPU seconds (user + system, all threads; what other work "
      "on the machine inflates least):\n\n"
      "| mesh | read cpu | MB/cpu-s | intake cpu | x ordered | measures cpu | "
      "process cpu "
      "| baseline cpu | cgal cpu | process/cgal cpu |\n"
      "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n");
  for (const Row& r : rows) {
    std::printf("| %s | %s | %s | %s | %s | %s | %s | %s | %s | %s |\n",
                r.name.c_str(), Ms(r.read_cpu).c_str(),
                r.read_cpu > 0
                    ? absl::StrFormat("%.0f", r.megabytes / r.read_cpu).c_str()
                    : "-",
                Ms(r.intake_cpu).c_str(),
                Ratio(r.intake_cpu / static_cast<double>(r.faces),
                      rows[0].intake_cpu / static_cast<double>(rows[0].faces))
                    .c_str(),
                Ms(r.measures_cpu).c_str(), Ms(r.process.cpu).c_str(),
                Ms(r.baseline.cpu).c_str(), Ms(r.cgal.cpu).c_str(),
                Ratio(r.process.cpu, r.cgal.cpu).c_str());
  }
  double load[3] = {0, 0, 0};
  if (getloadavg(load, 3) != 3) load[0] = 0;
  std::printf("\nload average at the end: %.1f on %u hardware threads\n",
              load[0], std::thread::hardware_concurrency());
  return 0;
}

}  // namespace
}  // namespace ridgeline

int main(int argc, char** argv) {
  ridgeline::TuneMallocForDetection();  // As the CLI and the server do.
  ridgeline::Flags flags;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    int value = 0;
    if (absl::StartsWith(arg, "--reps=") &&
        absl::SimpleAtoi(arg.substr(7), &value) && value > 0) {
      flags.reps = value;
    } else if (absl::StartsWith(arg, "--dir=")) {
      flags.dir = arg.substr(6);
    } else if (absl::StartsWith(arg, "--baseline=")) {
      flags.baseline = arg.substr(11);
    } else if (absl::StartsWith(arg, "--cgal=")) {
      flags.cgal = arg.substr(7);
    } else {
      std::fprintf(
          stderr,
          "usage: %s [--reps=N] [--dir=DIR] [--baseline=PATH] [--cgal=PATH]\n",
          argv[0]);
      return 2;
    }
  }
  return ridgeline::Run(flags);
}
