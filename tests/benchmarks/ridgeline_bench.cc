// ridgeline-bench: times every layer of Ridgeline on the same meshes in one
// run and prints one table. Every figure is the median of several
// repetitions; every ratio is against a baseline measured in this run on
// this machine, so the ratios mean something on any machine.
//
// Meshes: the largest shared real mesh (tests/data/crank.off) and a CAD-like
// box with a cylinder standing on it (tests/fixtures BoxWithCylinder: planar
// and cylindrical patches meeting at real creases, a concave loop, 8
// junctions) tessellated to 0.25M, 1M and 4M triangles, and at 1M again
// with every vertex moved along its normal by 5% of its edge length, and at
// 1M with its vertex and face ids shuffled (the file path, with an OBJ
// written in that order and the whole CLI process, is ridgeline-file-bench).
//
// Columns:
//   decode    DecodeDracoMesh of the buffer a client sends (default codec).
//   intake    BuildIntakeMesh: arrays -> validated half-edge mesh.
//   measures  ComputeMeasures alone (face normals, face angles, angle
//             defects) on the intake mesh: the paper's baseline pass.
//   detect    DetectFeatures minus its intake stage: measures, curves,
//             topology and output.
//   det/meas  detect / measures (the paper's 1 + eps).
//   rpc       FeatureClient::Detect of the encoded mesh against the real
//             FeatureService on 127.0.0.1 (in this process, its own port).
//   in-proc   RunDetectJob on the same buffer: the server's whole work
//             (digest, decode, intake, detection) without the RPC.
//   B/tri     peak RSS of a fresh process that reads the encoded buffer and
//             runs RunDetectJob on it (as a server does), per triangle.
// Then intake, measures and detect again in process CPU time (every
// thread's), which other work on the machine does not inflate.
// Then small meshes (10k triangles) per second with 1, 2 and 8 concurrent
// clients over loopback, against twice the single-thread in-process rate,
// and the server's CPU per request against the in-process job's
// (tests/benchmarks/client_table.h says why both, and why the clients run
// in another process).
// Then every stage on cones whose apex has valence 50k and 200k (a smooth
// cone, one over a star whose spokes all arrive at the apex as ridges and
// valleys, and a noisy one whose spokes are noisy crisp contenders), and
// crease gaps alone round a bare hub of sharp spokes with an open end on
// each: no stage may be quadratic in a vertex's valence.
//
// Usage: ridgeline-bench [--reps=N] [--quick]   (--quick: no 4M mesh)
//        ridgeline-bench [--reps=N] --mesh=I   (the table for mesh I only:
//        0 crank, 1 cad 0.25M, 2 cad 1M, 3 cad 1M noisy, 4 cad 1M
//        shuffled, 5 cad 4M)
//        ridgeline-bench [--reps=N] --profile=I   (DetectFeatures on mesh I
//        alone, for perf or callgrind; I may also be cone:K, star:K or
//        noisy:K, the hub cones below with apex valence K)
//        ridgeline-bench [--reps=N] --hubs   (the hub table only)
//        ridgeline-bench [--reps=N] --clients   (the small-mesh throughput
//        table only, N rounds)

#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <iterator>
#include <memory>
#include <string>
#include <string_view>
#include <thread>
#include <vector>

#include "absl/strings/match.h"
#include "absl/strings/numbers.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "absl/time/clock.h"
#include "absl/time/time.h"
#include "client/feature_client.h"
#include "core/detect.h"
#include "core/detect_options.h"
#include "core/measures.h"
#include "core/mesh_file_reader.h"
#include "core/mesh_intake.h"
#include "proto/draco_codec.h"
#include "proto/sha256.h"
#include "server/detect_job.h"
#include "server/malloc_policy.h"
#include "server/ridgeline_server.h"
#include "tests/benchmarks/bench_util.h"
#include "tests/benchmarks/client_table.h"
#include "tests/benchmarks/hub_table.h"
#include "tests/fixtures/analytic_fixtures.h"
#include "tests/fixtures/fixture_transforms.h"

namespace ridgeline {
namespace {

constexpr char kCrankPath[] = RIDGELINE_TEST_DATA_DIR "/crank.off";

struct BenchMesh {
  std::string name;
  // Builds the arrays (not timed).
  std::function<MeshArrays()> build;
  bool rpc = true;
};

// BoxWithCylinder(around) has 1.5 around^2 triangles; around stays a
// multiple of 8 so the square's corners fall on mesh rays.
std::vector<BenchMesh> Meshes(bool quick) {
  std::vector<BenchMesh> meshes;
  meshes.push_back({"crank (real)", [] {
                      absl::StatusOr<MeshArrays> m = ReadMeshFile(kCrankPath);
                      if (!m.ok()) {
                        std::fprintf(stderr, "%s\n",
                                     m.status().ToString().c_str());
                        std::exit(1);
                      }
                      return *std::move(m);
                    }});
  meshes.push_back({"cad 0.25M", [] { return BoxWithCylinder(408).mesh; }});
  meshes.push_back({"cad 1M", [] { return BoxWithCylinder(816).mesh; }});
  // The same with 5% vertex noise: the noisy path (line averaging,
  // core/line_smoothing.h) and its cost against the same measures pass.
  meshes.push_back(
      {"cad 1M noisy",
       [] { return WithNormalNoise(BoxWithCylinder(816), 0.05, 1).mesh; },
       /*rpc=*/false});
  // The 1M mesh with vertex and face ids shuffled: intake renumbers it for
  // locality (core/locality_order.h); every stage should cost the same.
  meshes.push_back({"cad 1M shuffled",
                    [] { return Shuffled(BoxWithCylinder(816).mesh, 1); },
                    /*rpc=*/false});
  if (!quick) {
    meshes.push_back({"cad 4M", [] { return BoxWithCylinder(1632).mesh; }});
  }
  return meshes;
}

double Seconds(const std::function<void()>& body) {
  const absl::Time start = absl::Now();
  body();
  return absl::ToDoubleSeconds(absl::Now() - start);
}

std::unique_ptr<FeatureClient> ConnectTo(const std::string& target) {
  ConnectionOptions options;
  options.target = target;
  return OrDie(FeatureClient::Connect(options), "connect");
}

DetectJob MakeJob(std::string encoded) {
  DetectJob job;
  job.sha256 = Sha256Digest(encoded);
  job.encoded = std::move(encoded);
  return job;
}

const MeshLimits kLimits{int64_t{1} << 40, int64_t{1} << 40, nullptr,
                         RIDGELINE_DRACO_DECODER};

// The child side of the peak-RSS figure: a fresh process reads the encoded
// mesh from `path` and runs RunDetectJob on it, as a server does with an
// upload; prints its peak RSS (buffer, decoding, intake, detection and the
// process itself) and the triangle count.
int RssChild(const std::string& path) {
  std::ifstream file(path, std::ios::binary);
  std::string encoded((std::istreambuf_iterator<char>(file)),
                      std::istreambuf_iterator<char>());
  const DetectJob job = MakeJob(std::move(encoded));
  const DetectionResult result =
      OrDie(RunDetectJob(job, kLimits, {}), "detect");
  std::ifstream status("/proc/self/status");
  std::string line;
  int64_t hwm_kb = 0;
  while (std::getline(status, line)) {
    if (absl::StartsWith(line, "VmHWM:")) {
      std::string digits;
      for (char c : line) {
        if (c >= '0' && c <= '9') digits += c;
      }
      (void)absl::SimpleAtoi(digits, &hwm_kb);
    }
  }
  std::printf("%lld %lld\n", static_cast<long long>(hwm_kb),
              static_cast<long long>(result.faces));
  return 0;
}

// This binary's path, to run it again as a child; empty if unknown.
std::string SelfPath() {
  char self[4096];
  const ssize_t n = readlink("/proc/self/exe", self, sizeof(self) - 1);
  return n > 0 ? std::string(self, static_cast<size_t>(n)) : std::string();
}

// Peak RSS per triangle of a child process detecting `encoded`; 0 on
// failure.
double PeakBytesPerTriangle(const std::string& encoded) {
  const std::string self = SelfPath();
  if (self.empty()) return 0;
  char path[] = "/tmp/ridgeline-bench-XXXXXX";
  const int fd = mkstemp(path);
  if (fd < 0) return 0;
  close(fd);
  std::ofstream(path, std::ios::binary) << encoded;
  const std::string command = absl::StrCat(self, " --rss_child=", path);
  FILE* pipe = popen(command.c_str(), "r");
  long long hwm_kb = 0, faces = 0;
  const int got =
      pipe == nullptr ? 0 : std::fscanf(pipe, "%lld %lld", &hwm_kb, &faces);
  if (pipe != nullptr) pclose(pipe);
  unlink(path);
  if (got != 2 || faces <= 0) return 0;
  return 1024.0 * static_cast<double>(hwm_kb) / static_cast<double>(faces);
}

// For a profiler (perf, callgrind): DetectFeatures on `arrays`, `reps`
// times, with the stage timings on stderr.
int ProfileChild(const MeshArrays& arrays, int reps) {
  for (int r = 0; r < reps; ++r) {
    const DetectionResult result =
        OrDie(DetectFeatures(arrays, DetectOptions{}, {}), "detect");
    for (const StageTiming& t : result.timings) {
      std::fprintf(stderr, "%s %.1f ms  ", t.stage.c_str(), 1e3 * t.seconds);
    }
    std::fprintf(stderr, "\n");
  }
  return 0;
}

// The mesh `--profile=` names: an index of Meshes(), or cone:K / star:K,
// HubCone(K, ...), or noisy:K, NoisyHubCone(K); false if it names none.
bool ProfileMesh(const std::string& name, MeshArrays& out) {
  int value = 0;
  for (const char* kind : {"cone:", "star:"}) {
    if (absl::StartsWith(name, kind) &&
        absl::SimpleAtoi(name.substr(5), &value) && value >= 3) {
      out = HubCone(value, kind[0] == 's');
      return true;
    }
  }
  if (absl::StartsWith(name, "noisy:") &&
      absl::SimpleAtoi(name.substr(6), &value) && value >= 3) {
    out = NoisyHubCone(value);
    return true;
  }
  const std::vector<BenchMesh> meshes = Meshes(false);
  if (!absl::SimpleAtoi(name, &value) || value < 0 ||
      value >= static_cast<int>(meshes.size())) {
    return false;
  }
  out = meshes[value].build();
  return true;
}

struct Row {
  std::string name;
  size_t faces = 0;
  double decode = 0, intake = 0, measures = 0, detect = 0;
  // Process CPU time of the same calls: what they cost without the other
  // work this machine may be running.
  double intake_cpu = 0, measures_cpu = 0, detect_cpu = 0;
  double rpc = 0, in_process = 0;
  double bytes_per_triangle = 0;
};

Row TimeMesh(const BenchMesh& mesh, int index, int reps,
             FeatureClient* client) {
  Row row;
  row.name = mesh.name;
  const MeshArrays arrays = mesh.build();
  row.faces = arrays.triangles.size();
  const DetectJob job = MakeJob(OrDie(EncodeDracoMesh(arrays, {}), "encode"));
  row.bytes_per_triangle = PeakBytesPerTriangle(job.encoded);
  std::vector<double> decode, intake, measures, detect, rpc, in_process;
  std::vector<double> intake_cpu, measures_cpu, detect_cpu;
  size_t edges = 0;
  for (int r = 0; r < reps; ++r) {
    decode.push_back(Seconds([&] {
      const MeshArrays decoded = OrDie(DecodeDracoMesh(job.encoded), "decode");
    }));
    {
      absl::StatusOr<IntakeMesh> built;
      double cpu = ProcessCpuSeconds();
      intake.push_back(Seconds([&] { built = BuildIntakeMesh(arrays); }));
      intake_cpu.push_back(ProcessCpuSeconds() - cpu);
      if (!built.ok()) OrDie(std::move(built), "intake");
      cpu = ProcessCpuSeconds();
      measures.push_back(Seconds([&] {
        OrDie(ComputeMeasures(built->mesh, built->non_manifold_edge,
                              built->normal_source_face),
              "measures");
      }));
      measures_cpu.push_back(ProcessCpuSeconds() - cpu);
    }
    // CPU time from the start of this call's own measures stage (its
    // progress report) to its end: the same stages as `detect`.
    double cpu_at_measures = 0;
    RunControl control;
    control.progress = [&](std::string_view stage, double) {
      if (stage == "measures") cpu_at_measures = ProcessCpuSeconds();
    };
    const DetectionResult result =
        OrDie(DetectFeatures(arrays, DetectOptions{}, control), "detect");
    detect_cpu.push_back(ProcessCpuSeconds() - cpu_at_measures);
    double seconds = 0;
    for (const StageTiming& t : result.timings) {
      if (t.stage != "intake") seconds += t.seconds;
    }
    detect.push_back(seconds);
    edges = result.edges.size();
    if (mesh.rpc && client != nullptr) {
      in_process.push_back(Seconds(
          [&] { OrDie(RunDetectJob(job, kLimits, {}), "in-process job"); }));
      DetectCall call;
      rpc.push_back(Seconds(
          [&] { OrDie(client->Detect(job.encoded, call), "Detect RPC"); }));
    }
  }
  row.decode = Median(decode);
  row.intake = Median(intake);
  row.measures = Median(measures);
  row.detect = Median(detect);
  row.intake_cpu = Median(intake_cpu);
  row.measures_cpu = Median(measures_cpu);
  row.detect_cpu = Median(detect_cpu);
  row.rpc = Median(rpc);
  row.in_process = Median(in_process);
  std::fprintf(stderr, "  %s: %zu triangles, %zu feature edges\n",
               mesh.name.c_str(), row.faces, edges);
  (void)index;
  return row;
}

const char* Verdict(bool met) { return met ? "met" : "MISSED"; }

// The hub target line, also under --hubs alone: a stage gone quadratic in
// a hub's valence (IsLine and EndFaces were once) reads 16 here.
bool PrintHubTarget(double hub_ratio) {
  std::printf(
      "  every stage at 4x a hub's valence <= 10x the time (linear 4, "
      "quadratic 16): %.1f %s\n",
      hub_ratio, Verdict(hub_ratio <= 10));
  return hub_ratio <= 10;
}

// The bench's server: any free port, the built decoder, and room for all 8
// throughput clients (the default queue, 4, would turn two of them away
// with RESOURCE_EXHAUSTED).
ServerOptions BenchServerOptions() {
  ServerOptions options;
  options.port = 0;
  options.queue_length = 8;
  options.draco_decoder = RIDGELINE_DRACO_DECODER;
  return options;
}

int Run(int reps, bool quick, int only) {
  std::vector<BenchMesh> meshes = Meshes(quick);
  if (only >= 0 && only < static_cast<int>(meshes.size())) {
    meshes = {meshes[only]};
  }
  std::unique_ptr<RidgelineServer> server =
      OrDie(RidgelineServer::Start(BenchServerOptions()), "server");
  const std::string target = absl::StrCat("127.0.0.1:", server->port());
  std::unique_ptr<FeatureClient> client = ConnectTo(target);

  std::vector<Row> rows;
  for (size_t i = 0; i < meshes.size(); ++i) {
    std::fprintf(stderr, "timing %s (%d repetitions)...\n",
                 meshes[i].name.c_str(), reps);
    rows.push_back(
        TimeMesh(meshes[i], static_cast<int>(i), reps, client.get()));
  }

  const ClientTable small =
      MeasureClientTable(SelfPath(), target, std::max(reps, 3));
  server->Drain();

  double load[3] = {0, 0, 0};
  if (getloadavg(load, 3) != 3) load[0] = 0;
  std::printf(
      "\nridgeline-bench: median of %d runs, %u hardware threads, load "
      "average %.1f at the end (other work shares these cores); ms unless "
      "said\n\n",
      reps, std::thread::hardware_concurrency(), load[0]);
  std::printf(
      "| mesh | triangles | decode | intake | measures | detect | det/meas "
      "| rpc | in-proc | rpc/in-proc | peak B/tri |\n");
  std::printf("|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n");
  for (const Row& r : rows) {
    std::printf("| %s | %zu | %s | %s | %s | %s | %s | %s | %s | %s | %s |\n",
                r.name.c_str(), r.faces, FormatMs(r.decode).c_str(),
                FormatMs(r.intake).c_str(), FormatMs(r.measures).c_str(),
                FormatMs(r.detect).c_str(),
                FormatRatio(r.detect, r.measures).c_str(),
                FormatMs(r.rpc).c_str(), FormatMs(r.in_process).c_str(),
                FormatRatio(r.rpc, r.in_process).c_str(),
                r.bytes_per_triangle > 0
                    ? absl::StrFormat("%.0f", r.bytes_per_triangle).c_str()
                    : "-");
  }
  std::printf(
      "\nthe same, in process CPU time (all threads; immune to other load):"
      "\n\n| mesh | intake cpu | measures cpu | detect cpu | det/meas cpu "
      "|\n|---|---:|---:|---:|---:|\n");
  for (const Row& r : rows) {
    std::printf("| %s | %s | %s | %s | %s |\n", r.name.c_str(),
                FormatMs(r.intake_cpu).c_str(),
                FormatMs(r.measures_cpu).c_str(),
                FormatMs(r.detect_cpu).c_str(),
                FormatRatio(r.detect_cpu, r.measures_cpu).c_str());
  }
  PrintClientTable(small);
  const double hub_ratio = PrintHubTable(reps);

  // The targets, judged on the figures above.
  const Row* one = nullptr;
  const Row* four = nullptr;
  for (const Row& r : rows) {
    if (r.name == "cad 1M") one = &r;
    if (r.name == "cad 4M") four = &r;
  }
  std::printf("\ntargets:\n");
  if (one != nullptr) {
    for (const Row* r : {one, four}) {
      if (r == nullptr) continue;
      std::printf("  detect/measures <= 1.3 (%s): %.2f %s\n", r->name.c_str(),
                  r->detect / r->measures,
                  Verdict(r->detect <= 1.3 * r->measures));
    }
    std::printf("  detect 1M <= 150 ms: %.1f ms %s\n", 1e3 * one->detect,
                Verdict(one->detect <= 0.150));
    std::printf("  intake 1M <= 250 ms: %.1f ms %s\n", 1e3 * one->intake,
                Verdict(one->intake <= 0.250));
    if (four != nullptr) {
      const double t1 = one->intake + one->detect;
      const double t4 = four->intake + four->detect;
      std::printf("  intake+detect 4M <= 4.5 x 1M: %.2f x %s\n", t4 / t1,
                  Verdict(t4 <= 4.5 * t1));
    }
    std::printf("  rpc/in-process 1M <= 1.2: %.2f %s\n",
                one->rpc / one->in_process,
                Verdict(one->rpc <= 1.2 * one->in_process));
  }
  double worst_bytes = 0;
  for (const Row& r : rows) {
    if (r.faces >= 900000) {  // The "1M" and "4M" meshes.
      worst_bytes = std::max(worst_bytes, r.bytes_per_triangle);
    }
  }
  std::printf("  peak RSS <= 400 B/tri (>= 1M): %.0f %s\n", worst_bytes,
              Verdict(worst_bytes > 0 && worst_bytes <= 400));
  PrintHubTarget(hub_ratio);
  PrintClientTargets(small);
  return 0;
}

// --clients: the small-mesh throughput table and its targets alone.
int RunClients(int reps) {
  std::unique_ptr<RidgelineServer> server =
      OrDie(RidgelineServer::Start(BenchServerOptions()), "server");
  const ClientTable table = MeasureClientTable(
      SelfPath(), absl::StrCat("127.0.0.1:", server->port()), reps);
  server->Drain();
  PrintClientTable(table);
  std::printf("\ntargets:\n");
  return PrintClientTargets(table) ? 0 : 1;
}

}  // namespace
}  // namespace ridgeline

int main(int argc, char** argv) {
  // As ridgeline-server does, so the in-process server is the real one.
  ridgeline::TuneMallocForDetection();
  int reps = 5;
  bool quick = false;
  int only = -1;
  bool clients = false;
  ridgeline::MeshArrays profiled;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    int value = 0;
    if (absl::StartsWith(arg, "--rss_child=")) {
      return ridgeline::RssChild(arg.substr(12));
    } else if (absl::StartsWith(arg, "--clients_child=")) {
      return ridgeline::ClientsChild(arg.substr(16));
    } else if (arg == "--clients") {
      clients = true;
    } else if (absl::StartsWith(arg, "--profile=") &&
               ridgeline::ProfileMesh(arg.substr(10), profiled)) {
      return ridgeline::ProfileChild(profiled, reps);
    } else if (absl::StartsWith(arg, "--reps=") &&
               absl::SimpleAtoi(arg.substr(7), &value) && value > 0) {
      reps = value;
    } else if (absl::StartsWith(arg, "--mesh=") &&
               absl::SimpleAtoi(arg.substr(7), &value)) {
      only = value;
    } else if (arg == "--hubs") {
      std::printf("\n");
      return ridgeline::PrintHubTarget(ridgeline::PrintHubTable(reps)) ? 0 : 1;
    } else if (arg == "--quick") {
      quick = true;
    } else {
      std::fprintf(stderr, "usage: %s [--reps=N] [--quick]\n", argv[0]);
      return 2;
    }
  }
  if (clients) return ridgeline::RunClients(reps);
  return ridgeline::Run(reps, quick, only);
}
