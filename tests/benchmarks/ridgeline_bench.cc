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
//   det/meas  detect / measures (the paper's 1 + eps), read per pair: the
//             two timed back to back, the median of the pairs' ratios
//             (tests/benchmarks/pass_pairs.h says why).
//   rpc       FeatureClient::Detect of the encoded mesh against the real
//             FeatureService on 127.0.0.1 (in this process, its own port).
//   in-proc   RunDetectJob on the same buffer: the server's whole work
//             (digest, decode, intake, detection) without the RPC.
//   B/tri     peak RSS of a fresh process that reads the encoded buffer and
//             runs RunDetectJob on it (as a server does), per triangle.
// Intake, measures and detect are medians of --pairs (15) pairs on the
// target meshes (cad 1M and 4M), of --reps (5) on the others; the rest of
// --reps runs. Then intake, measures and detect again in process CPU time
// (every thread's), which other work on the machine inflates far less, with
// the ratio's quartiles and range over its pairs: the CPU ratio is the one
// the target is judged by.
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
// Usage: ridgeline-bench [--reps=N] [--pairs=N] [--quick]   (--quick: no 4M
//        mesh)
//        ridgeline-bench [--pairs=N] --ratio   (the detect/measures pairs on
//        cad 1M and the target alone, about 15 s)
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
#include "tests/benchmarks/pass_pairs.h"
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
  // The detect/measures target is judged on it: timed in more
  // pairs (--pairs) than the others (--reps).
  bool target = false;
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
  meshes.push_back({"cad 1M", [] { return BoxWithCylinder(816).mesh; },
                    /*rpc=*/true, /*target=*/true});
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
    meshes.push_back({"cad 4M", [] { return BoxWithCylinder(1632).mesh; },
                      /*rpc=*/true, /*target=*/true});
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
  // Intake, measures, detect and their ratio (tests/benchmarks/pass_pairs.h).
  PassTimes passes;
  double decode = 0, rpc = 0, in_process = 0;
  double bytes_per_triangle = 0;
};

// The transport columns: decode, the in-process job and the RPC, `reps`
// times each (after the passes, so their buffers do not move the heap
// under a timed pair).
void TimeTransport(const DetectJob& job, int reps, FeatureClient* client,
                   Row& row) {
  std::vector<double> decode, rpc, in_process;
  for (int r = 0; r < reps; ++r) {
    decode.push_back(Seconds([&] {
      const MeshArrays decoded = OrDie(DecodeDracoMesh(job.encoded), "decode");
    }));
    if (client != nullptr) {
      in_process.push_back(Seconds(
          [&] { OrDie(RunDetectJob(job, kLimits, {}), "in-process job"); }));
      DetectCall call;
      rpc.push_back(Seconds(
          [&] { OrDie(client->Detect(job.encoded, call), "Detect RPC"); }));
    }
  }
  row.decode = Median(decode);
  row.rpc = Median(rpc);
  row.in_process = Median(in_process);
}

Row TimeMesh(const BenchMesh& mesh, int reps, int pairs,
             FeatureClient* client) {
  Row row;
  row.name = mesh.name;
  const MeshArrays arrays = mesh.build();
  row.faces = arrays.triangles.size();
  const DetectJob job = MakeJob(OrDie(EncodeDracoMesh(arrays, {}), "encode"));
  row.bytes_per_triangle = PeakBytesPerTriangle(job.encoded);
  row.passes = TimePasses(arrays, mesh.target ? pairs : reps);
  std::fprintf(stderr,
               "  %s: %zu triangles, %lld feature edges; each pair's "
               "detect/measures cpu:%s\n",
               mesh.name.c_str(), row.faces,
               static_cast<long long>(row.passes.feature_edges),
               row.passes.cpu_ratios.c_str());
  TimeTransport(job, reps, mesh.rpc ? client : nullptr, row);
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

void PrintTables(const std::vector<Row>& rows, int reps, int pairs) {
  double load[3] = {0, 0, 0};
  if (getloadavg(load, 3) != 3) load[0] = 0;
  std::printf(
      "\nridgeline-bench: medians of %d runs (intake, measures and detect: "
      "of %d pairs on the target meshes, cad 1M and 4M), %u hardware "
      "threads, load average %.1f at the end (other work shares these "
      "cores); ms unless said\n\n",
      reps, pairs, std::thread::hardware_concurrency(), load[0]);
  std::printf(
      "| mesh | triangles | decode | intake | measures | detect | det/meas "
      "| rpc | in-proc | rpc/in-proc | peak B/tri |\n");
  std::printf("|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n");
  for (const Row& r : rows) {
    const PassTimes& p = r.passes;
    std::printf("| %s | %zu | %s | %s | %s | %s | %.2f | %s | %s | %s | %s |\n",
                r.name.c_str(), r.faces, FormatMs(r.decode).c_str(),
                FormatMs(p.intake).c_str(), FormatMs(p.measures).c_str(),
                FormatMs(p.detect).c_str(), p.ratio.median,
                FormatMs(r.rpc).c_str(), FormatMs(r.in_process).c_str(),
                FormatRatio(r.rpc, r.in_process).c_str(),
                r.bytes_per_triangle > 0
                    ? absl::StrFormat("%.0f", r.bytes_per_triangle).c_str()
                    : "-");
  }
  std::printf(
      "\nthe same, in process CPU time (all threads), det/meas cpu with the "
      "quartiles and range of its pairs:\n\n| mesh | pairs | intake cpu | "
      "measures cpu | detect cpu | det/meas cpu | quartiles | range "
      "|\n|---|---:|---:|---:|---:|---:|---:|---:|\n");
  for (const Row& r : rows) {
    const PassTimes& p = r.passes;
    std::printf("| %s | %d | %s | %s | %s | %.2f | %.2f-%.2f | %.2f-%.2f |\n",
                r.name.c_str(), p.pairs, FormatMs(p.intake_cpu).c_str(),
                FormatMs(p.measures_cpu).c_str(),
                FormatMs(p.detect_cpu).c_str(), p.ratio_cpu.median,
                p.ratio_cpu.low, p.ratio_cpu.high, p.ratio_cpu.min,
                p.ratio_cpu.max);
  }
  std::printf(
      "\ndet/meas: a whole detection (from its own measures stage to its "
      "end, every thread) against the measures pass alone on the same mesh, "
      "timed as a pair back to back; the median of the pairs' ratios. Judge "
      "by CPU: the measures pass runs on two threads and most of detection "
      "on one, so the wall ratio rises the freer the second core is "
      "(tests/benchmarks/pass_pairs.h).\n");
}

// The ratio target on cad 1M and 4M: CPU decides; wall is shown with its
// quartiles, since it moves with the second core's load.
void PrintRatioTargets(const std::vector<Row>& rows) {
  for (const Row& r : rows) {
    if (r.name != "cad 1M" && r.name != "cad 4M") continue;
    const RatioSpread& c = r.passes.ratio_cpu;
    const RatioSpread& w = r.passes.ratio;
    std::printf(
        "  detect/measures <= 1.3 (%s, cpu, median of %d pairs): %.2f "
        "(quartiles %.2f-%.2f) %s; wall %.2f (quartiles %.2f-%.2f)\n",
        r.name.c_str(), r.passes.pairs, c.median, c.low, c.high,
        Verdict(c.median <= 1.3), w.median, w.low, w.high);
  }
}

void PrintTargets(const std::vector<Row>& rows) {
  const Row* one = nullptr;
  const Row* four = nullptr;
  for (const Row& r : rows) {
    if (r.name == "cad 1M") one = &r;
    if (r.name == "cad 4M") four = &r;
  }
  PrintRatioTargets(rows);
  if (one != nullptr) {
    const PassTimes& p1 = one->passes;
    std::printf("  detect 1M <= 150 ms: %.1f ms %s\n", 1e3 * p1.detect,
                Verdict(p1.detect <= 0.150));
    std::printf("  intake 1M <= 250 ms: %.1f ms %s\n", 1e3 * p1.intake,
                Verdict(p1.intake <= 0.250));
    if (four != nullptr) {
      const double t1 = p1.intake + p1.detect;
      const double t4 = four->passes.intake + four->passes.detect;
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
}

int Run(int reps, int pairs, bool quick, int only) {
  std::vector<BenchMesh> meshes = Meshes(quick);
  if (only >= 0 && only < static_cast<int>(meshes.size())) {
    meshes = {meshes[only]};
  }
  std::unique_ptr<RidgelineServer> server =
      OrDie(RidgelineServer::Start(BenchServerOptions()), "server");
  const std::string target = absl::StrCat("127.0.0.1:", server->port());
  std::unique_ptr<FeatureClient> client = ConnectTo(target);

  std::vector<Row> rows;
  for (const BenchMesh& mesh : meshes) {
    std::fprintf(stderr, "timing %s (%d repetitions)...\n", mesh.name.c_str(),
                 mesh.target ? pairs : reps);
    rows.push_back(TimeMesh(mesh, reps, pairs, client.get()));
  }

  const ClientTable small =
      MeasureClientTable(SelfPath(), target, std::max(reps, 3));
  server->Drain();

  PrintTables(rows, reps, pairs);
  PrintClientTable(small);
  const double hub_ratio = PrintHubTable(reps);

  // The targets, judged on the figures above.
  std::printf("\ntargets:\n");
  PrintTargets(rows);
  PrintHubTarget(hub_ratio);
  PrintClientTargets(small);
  return 0;
}

// --ratio: the detect/measures pairs on cad 1M and their target alone.
int RunRatio(int pairs) {
  const std::vector<BenchMesh> meshes = Meshes(true);
  const BenchMesh& one = meshes[2];
  std::fprintf(stderr, "timing %s (%d pairs)...\n", one.name.c_str(), pairs);
  Row row;
  row.name = one.name;
  const MeshArrays arrays = one.build();
  row.faces = arrays.triangles.size();
  row.passes = TimePasses(arrays, pairs);
  std::fprintf(stderr, "  each pair's detect/measures cpu:%s\n",
               row.passes.cpu_ratios.c_str());
  PrintTables({row}, 0, pairs);
  std::printf("\ntargets:\n");
  PrintRatioTargets({row});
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
  int pairs = 15;
  bool quick = false;
  bool ratio = false;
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
    } else if (absl::StartsWith(arg, "--pairs=") &&
               absl::SimpleAtoi(arg.substr(8), &value) && value > 0) {
      pairs = value;
    } else if (arg == "--ratio") {
      ratio = true;
    } else if (absl::StartsWith(arg, "--mesh=") &&
               absl::SimpleAtoi(arg.substr(7), &value)) {
      only = value;
    } else if (arg == "--hubs") {
      std::printf("\n");
      return ridgeline::PrintHubTarget(ridgeline::PrintHubTable(reps)) ? 0 : 1;
    } else if (arg == "--quick") {
      quick = true;
    } else {
      std::fprintf(stderr, "usage: %s [--reps=N] [--pairs=N] [--quick]\n",
                   argv[0]);
      return 2;
    }
  }
  if (clients) return ridgeline::RunClients(reps);
  if (ratio) return ridgeline::RunRatio(pairs);
  return ridgeline::Run(reps, pairs, quick, only);
}
