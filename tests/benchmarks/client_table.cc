#include "tests/benchmarks/client_table.h"

#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cstdint>
#include <cstdio>
#include <memory>
#include <thread>
#include <vector>

#include "absl/strings/numbers.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_split.h"
#include "absl/time/clock.h"
#include "absl/time/time.h"
#include "client/feature_client.h"
#include "proto/draco_codec.h"
#include "proto/sha256.h"
#include "server/detect_job.h"
#include "tests/benchmarks/bench_util.h"
#include "tests/fixtures/analytic_fixtures.h"

namespace ridgeline {
namespace {

const MeshLimits kLimits{int64_t{1} << 40, int64_t{1} << 40, nullptr,
                         RIDGELINE_DRACO_DECODER};
constexpr int kClientCounts[] = {1, 2, 8};
constexpr absl::Duration kSlice = absl::Seconds(1);

// The small mesh (BoxWithCylinder(80), 9,440 triangles) as a client sends
// it; the same bytes in both processes.
DetectJob SmallJob() {
  DetectJob job;
  job.encoded = OrDie(EncodeDracoMesh(BoxWithCylinder(80).mesh, {}), "encode");
  job.sha256 = Sha256Digest(job.encoded);
  return job;
}

// RunDetectJob back to back on this thread for one slice.
ClientRate InProcessRate(const DetectJob& job) {
  OrDie(RunDetectJob(job, kLimits, {}), "warm-up");
  int64_t done = 0;
  const double cpu = ProcessCpuSeconds();
  const absl::Time start = absl::Now();
  while (absl::Now() - start < kSlice) {
    OrDie(RunDetectJob(job, kLimits, {}), "job");
    ++done;
  }
  const double seconds = absl::ToDoubleSeconds(absl::Now() - start);
  const double used = ProcessCpuSeconds() - cpu;
  ClientRate rate;
  rate.per_second = static_cast<double>(done) / seconds;
  rate.server_cpu_per_request = used / static_cast<double>(done);
  rate.server_cores = used / seconds;
  return rate;
}

// `clients` clients in a child process for one slice; this process's CPU
// is counted from the child's "ready" to its report.
ClientRate ChildRate(const std::string& self, const std::string& target,
                     int clients) {
  const std::string command =
      absl::StrCat(self, " --clients_child=", target, ",", clients, ",",
                   absl::ToInt64Milliseconds(kSlice));
  FILE* pipe = popen(command.c_str(), "r");
  if (pipe == nullptr) OrDie<int>(absl::InternalError("popen"), "clients");
  char ready[16] = {0};
  long long done = 0, failed = 0;
  double child_cpu = 0, child_wall = 0;
  int got = std::fscanf(pipe, "%15s", ready);
  const double cpu = ProcessCpuSeconds();
  const absl::Time start = absl::Now();
  got += std::fscanf(pipe, "%lld %lld %lf %lf", &done, &failed, &child_cpu,
                     &child_wall);
  const double seconds = absl::ToDoubleSeconds(absl::Now() - start);
  const double used = ProcessCpuSeconds() - cpu;
  pclose(pipe);
  if (got != 5 || done <= 0 || child_wall <= 0) {
    OrDie<int>(absl::InternalError("no report"), "clients child");
  }
  if (failed > 0) {
    std::fprintf(stderr, "  %d clients: %lld failed calls\n", clients, failed);
  }
  ClientRate rate;
  rate.clients = clients;
  rate.per_second = static_cast<double>(done) / child_wall;
  rate.server_cpu_per_request = used / static_cast<double>(done);
  rate.server_cores = used / seconds;
  rate.client_cores = child_cpu / child_wall;
  return rate;
}

// Medians over the rounds of the row at `index` (0 the baseline).
struct Summary {
  double per_second = 0, of_two_single = 0, server_cpu = 0, cpu_ratio = 0;
  double server_cores = 0, client_cores = 0;
};

Summary Summarize(const ClientTable& table, size_t index) {
  std::vector<double> rate, of_two, cpu, ratio, cores, client;
  for (const std::vector<ClientRate>& round : table.rounds) {
    const ClientRate& base = round[0];
    const ClientRate& r = round[index];
    rate.push_back(r.per_second);
    of_two.push_back(r.per_second / (2 * base.per_second));
    cpu.push_back(r.server_cpu_per_request);
    ratio.push_back(r.server_cpu_per_request / base.server_cpu_per_request);
    cores.push_back(r.server_cores);
    client.push_back(r.client_cores);
  }
  return {Median(rate),  Median(of_two), Median(cpu),
          Median(ratio), Median(cores),  Median(client)};
}

}  // namespace

ClientTable MeasureClientTable(const std::string& self,
                               const std::string& target, int rounds) {
  std::fprintf(stderr, "small-mesh throughput (%d rounds)...\n", rounds);
  const DetectJob job = SmallJob();
  ClientTable table;
  table.triangles = BoxWithCylinder(80).mesh.triangles.size();
  for (int r = 0; r < rounds; ++r) {
    std::vector<ClientRate> round = {InProcessRate(job)};
    for (int clients : kClientCounts) {
      round.push_back(ChildRate(self, target, clients));
    }
    table.rounds.push_back(std::move(round));
  }
  return table;
}

void PrintClientTable(const ClientTable& table) {
  const Summary base = Summarize(table, 0);
  std::printf(
      "\nsmall mesh (%zu triangles), median of %zu rounds, each an "
      "in-process run then 1, 2 and 8 clients (another process) back to "
      "back: single-thread in-process %.1f req/s, %.2f ms CPU each, on %.2f "
      "cores\n\n",
      table.triangles, table.rounds.size(), base.per_second,
      1e3 * base.server_cpu, base.server_cores);
  std::printf(
      "| clients | req/s | of 2 x single-thread | server cpu ms/req | x "
      "in-process cpu | server cores | clients' cores |\n"
      "|---:|---:|---:|---:|---:|---:|---:|\n");
  for (size_t i = 1; i <= std::size(kClientCounts); ++i) {
    const Summary s = Summarize(table, i);
    std::printf("| %d | %.1f | %.0f%% | %.2f | %.2f | %.2f | %.2f |\n",
                kClientCounts[i - 1], s.per_second, 100 * s.of_two_single,
                1e3 * s.server_cpu, s.cpu_ratio, s.server_cores,
                s.client_cores);
  }
}

bool PrintClientTargets(const ClientTable& table) {
  const Summary eight = Summarize(table, std::size(kClientCounts));
  std::printf(
      "  8 clients' server CPU per request <= 1.25 x in-process (80%% of 2 x "
      "single-thread on two free cores): %.2f %s\n",
      eight.cpu_ratio, eight.cpu_ratio <= 1.25 ? "met" : "MISSED");
  std::printf(
      "  8 clients >= 80%% of 2 x single-thread (needs two idle cores; the "
      "server had %.2f): %.0f%% %s\n",
      eight.server_cores, 100 * eight.of_two_single,
      eight.of_two_single >= 0.8 ? "met" : "MISSED");
  return eight.cpu_ratio <= 1.25;
}

int ClientsChild(const std::string& spec) {
  const std::vector<std::string> parts = absl::StrSplit(spec, ',');
  int clients = 0;
  int64_t ms = 0;
  if (parts.size() != 3 || !absl::SimpleAtoi(parts[1], &clients) ||
      !absl::SimpleAtoi(parts[2], &ms) || clients < 1 || ms < 1) {
    std::fprintf(stderr, "--clients_child=TARGET,CLIENTS,MILLISECONDS\n");
    return 2;
  }
  const DetectJob job = SmallJob();
  std::vector<std::unique_ptr<FeatureClient>> connections;
  for (int i = 0; i < clients; ++i) {
    ConnectionOptions options;
    options.target = parts[0];
    connections.push_back(OrDie(FeatureClient::Connect(options), "connect"));
    OrDie(connections.back()->Detect(job.encoded, DetectCall()), "warm-up");
  }
  std::atomic<int64_t> done{0}, failed{0};
  std::printf("ready\n");
  std::fflush(stdout);
  const double cpu = ProcessCpuSeconds();
  const absl::Time start = absl::Now();
  const absl::Time end = start + absl::Milliseconds(ms);
  std::vector<std::thread> threads;
  for (int i = 0; i < clients; ++i) {
    threads.emplace_back([&, i] {
      while (absl::Now() < end) {
        const bool ok = connections[i]->Detect(job.encoded, DetectCall()).ok();
        (ok ? done : failed).fetch_add(1);
      }
    });
  }
  for (std::thread& t : threads) t.join();
  const double wall = absl::ToDoubleSeconds(absl::Now() - start);
  std::printf("%lld %lld %.6f %.6f\n", static_cast<long long>(done.load()),
              static_cast<long long>(failed.load()), ProcessCpuSeconds() - cpu,
              wall);
  std::fflush(stdout);
  return 0;
}

}  // namespace ridgeline
