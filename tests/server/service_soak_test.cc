// A bounded loopback soak: several clients mix good, malformed, bomb,
// oversized, cancelled and stalled requests against one real server for
// a fixed time (RIDGELINE_SOAK_SECONDS, default 20). Checks that every
// request the server saw has exactly one log line whose status is the one
// its client got, that every good request succeeded (the clients never
// exceed the server's capacity), and that the server's peak RSS stays
// within the bound server/CONFIGURATION.md documents. Prints p50/p99 of
// the good requests and the peak RSS: figures, never asserted on.
#include <signal.h>

#include <algorithm>
#include <atomic>
#include <cstdlib>
#include <fstream>
#include <map>
#include <mutex>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include "absl/strings/match.h"
#include "absl/strings/numbers.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_split.h"
#include "absl/time/clock.h"
#include "grpcpp/client_context.h"
#include "gtest/gtest.h"
#include "proto/draco_codec.h"
#include "ridgeline/v1/feature_service.grpc.pb.h"
#include "tests/fixtures/analytic_fixtures.h"
#include "tests/proto/draco_bombs.h"
#include "tests/server/raw_detect.h"
#include "tests/server/server_process.h"

namespace ridgeline {
namespace {

constexpr int kClients = 6;  // Below the capacity of 2 workers + 6 queued.
constexpr int64_t kMaxUploadBytes = 8 << 20;

enum class Kind { kGood, kMalformed, kBomb, kOversized, kCancelled, kStalled };
constexpr Kind kKinds[] = {Kind::kGood,      Kind::kMalformed, Kind::kGood,
                           Kind::kBomb,      Kind::kGood,      Kind::kOversized,
                           Kind::kCancelled, Kind::kStalled};

struct Outcome {
  Kind kind;
  grpc::StatusCode code;
  double seconds;
};

// Peak resident set (VmHWM) of `pid`, MiB.
double PeakRssMiB(pid_t pid) {
  std::ifstream status(absl::StrCat("/proc/", pid, "/status"));
  std::string line;
  while (std::getline(status, line)) {
    if (absl::StartsWith(line, "VmHWM:")) {
      double kib = 0;
      if (absl::SimpleAtod(absl::StripAsciiWhitespace(
                               absl::StripSuffix(line.substr(6), "kB")),
                           &kib)) {
        return kib / 1024;
      }
    }
  }
  return -1;
}

class Soak {
 public:
  explicit Soak(const std::string& target) : channel_(PlainChannel(target)) {
    DracoEncodeOptions options;
    options.method = DracoMethod::kSequential;
    meshes_ = {*EncodeDracoMesh(Cube(4).mesh, {}),
               *EncodeDracoMesh(Sphere(24).mesh, options),
               *EncodeDracoMesh(Cube(40).mesh, options)};
  }

  // One request of `kind` named `id`; the status its client saw.
  grpc::StatusCode Run(Kind kind, const std::string& id, std::mt19937* rng) {
    const std::string& mesh = meshes_[(*rng)() % meshes_.size()];
    std::vector<v1::DetectRequest> requests;
    RawOptions options;
    switch (kind) {
      case Kind::kGood:
        requests = Requests(mesh);
        break;
      case Kind::kMalformed: {
        std::string broken = mesh;
        for (int i = 0; i < 8; ++i) broken[(*rng)() % broken.size()] ^= 0x5a;
        requests = Requests(broken.substr(0, broken.size() * 3 / 4));
        requests[0].mutable_header()->clear_sha256();
        break;
      }
      case Kind::kBomb:
        requests = Requests(EdgebreakerBomb(40'000'000));
        break;
      case Kind::kOversized:
        requests = {Header(mesh)};
        requests[0].mutable_header()->set_total_bytes(kMaxUploadBytes + 1);
        break;
      case Kind::kStalled:
        requests = {Header(mesh)};
        options.close_writes = false;
        break;
      case Kind::kCancelled:
        return Cancelled(mesh, id);
    }
    requests[0].mutable_header()->set_request_id(id);
    return RawDetect(channel_, requests, options).status.error_code();
  }

 private:
  // Sends the header and half the chunks, then cancels.
  grpc::StatusCode Cancelled(const std::string& mesh, const std::string& id) {
    auto stub = v1::FeatureService::NewStub(channel_);
    grpc::ClientContext context;
    auto stream = stub->Detect(&context);
    std::vector<v1::DetectRequest> requests = Requests(mesh, 1024);
    requests[0].mutable_header()->set_request_id(id);
    for (size_t i = 0; i < requests.size() / 2 + 1; ++i) {
      stream->Write(requests[i]);
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
    context.TryCancel();
    return stream->Finish().error_code();
  }

  std::shared_ptr<grpc::Channel> channel_;
  std::vector<std::string> meshes_;
};

// Log lines by request id: their statuses.
std::map<std::string, std::vector<std::string>> StatusesById(
    const std::string& log) {
  std::map<std::string, std::vector<std::string>> out;
  for (absl::string_view line : absl::StrSplit(log, '\n')) {
    const size_t id_at = line.find("request_id=\"");
    const size_t status_at = line.find(" status=");
    if (id_at == line.npos || status_at == line.npos) continue;
    const size_t id_end = line.find('"', id_at + 12);
    absl::string_view status = line.substr(status_at + 8);
    status = status.substr(0, status.find(' '));
    out[std::string(line.substr(id_at + 12, id_end - id_at - 12))].push_back(
        std::string(status));
  }
  return out;
}

double Percentile(std::vector<double> v, double p) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, static_cast<size_t>(p * v.size()))];
}

TEST(ServiceSoakTest, MixedHostileLoadLosesNothing) {
  const char* env = std::getenv("RIDGELINE_SOAK_SECONDS");
  const absl::Duration length = absl::Seconds(env ? std::atoi(env) : 20);
  absl::StatusOr<ServerProcess> server = ServerProcess::Start(
      {"--workers=2", "--queue_length=6", "--upload_idle_timeout=1s",
       "--write_timeout=5s",
       absl::StrCat("--max_upload_bytes=", kMaxUploadBytes)});
  ASSERT_TRUE(server.ok()) << server.status();
  Soak soak(server->target());
  std::mutex mu;
  std::map<std::string, Outcome> outcomes;
  const absl::Time end = absl::Now() + length;
  std::vector<std::thread> clients;
  for (int c = 0; c < kClients; ++c) {
    clients.emplace_back([&, c] {
      std::mt19937 rng(c);
      for (int n = 0; absl::Now() < end; ++n) {
        const Kind kind = kKinds[(n + c) % std::size(kKinds)];
        const std::string id = absl::StrCat("soak-", c, "-", n);
        const absl::Time start = absl::Now();
        const grpc::StatusCode code = soak.Run(kind, id, &rng);
        std::lock_guard<std::mutex> lock(mu);
        outcomes[id] = {kind, code, absl::ToDoubleSeconds(absl::Now() - start)};
      }
    });
  }
  for (auto& t : clients) t.join();
  const double peak_mib = PeakRssMiB(server->pid());
  ASSERT_EQ(server->Terminate(), 0);
  const auto logged = StatusesById(server->Log());

  std::vector<double> good_seconds;
  std::map<Kind, int> counts;
  int refused_before_header = 0;
  for (const auto& [id, outcome] : outcomes) {
    ++counts[outcome.kind];
    const auto it = logged.find(id);
    // A cancel can beat the header to the server: then no line is right.
    if (outcome.kind == Kind::kCancelled && it == logged.end()) continue;
    // A call refused at admission is logged before its header is read, so
    // without its id. Each client's stalled upload follows its cancelled
    // call, whose cancel returns to the client before the server has freed
    // that call's slot: the stalled one may then find the server full.
    if (outcome.kind == Kind::kStalled && it == logged.end() &&
        outcome.code == grpc::StatusCode::RESOURCE_EXHAUSTED) {
      ++refused_before_header;
      continue;
    }
    ASSERT_NE(it, logged.end())
        << id << " (kind " << static_cast<int>(outcome.kind) << ", client got "
        << outcome.code << ")";
    ASSERT_EQ(it->second.size(), 1u) << id;
    EXPECT_EQ(it->second[0], absl::StatusCodeToString(
                                 static_cast<absl::StatusCode>(outcome.code)))
        << id;
    if (outcome.kind == Kind::kGood) {
      EXPECT_EQ(outcome.code, grpc::StatusCode::OK) << id;
      good_seconds.push_back(outcome.seconds);
    }
  }
  // Each of those refusals still has its line, under no id.
  const auto unnamed = logged.find("");
  EXPECT_LE(refused_before_header,
            unnamed == logged.end()
                ? 0
                : std::count(unnamed->second.begin(), unnamed->second.end(),
                             "RESOURCE_EXHAUSTED"));
  EXPECT_GT(counts[Kind::kGood], 0);
  EXPECT_GT(counts[Kind::kStalled], refused_before_header);
  // server/CONFIGURATION.md: base + capacity x (1.5 x max_upload_bytes + 4 MiB)
  // + workers x detection of the largest mesh (Cube(40): ~20 MiB).
  const double bound_mib = 120 + 8 * (1.5 * 8 + 4) + 2 * 20;
  EXPECT_LT(peak_mib, bound_mib);
  std::printf(
      "soak: %zu requests in %s from %d clients (good %d, malformed %d, "
      "bomb %d, oversized %d, cancelled %d, stalled %d, of which refused "
      "at admission %d); good p50 %.1f ms, p99 %.1f ms; server peak RSS "
      "%.0f MiB (bound %.0f)\n",
      outcomes.size(), absl::FormatDuration(length).c_str(), kClients,
      counts[Kind::kGood], counts[Kind::kMalformed], counts[Kind::kBomb],
      counts[Kind::kOversized], counts[Kind::kCancelled],
      counts[Kind::kStalled], refused_before_header,
      1000 * Percentile(good_seconds, 0.5),
      1000 * Percentile(good_seconds, 0.99), peak_mib, bound_mib);
}

}  // namespace
}  // namespace ridgeline
