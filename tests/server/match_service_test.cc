// The Match rpc against a real server process: remote equals local (JSON
// byte for byte, lossless and quantized, both Draco codings), the CLI's two
// modes agree, and bad input gets Detect's exact codes while a good Match
// still succeeds.
#include <memory>
#include <string>
#include <vector>

#include "absl/strings/match.h"
#include "client/feature_client.h"
#include "client/match_json.h"
#include "core/detect_and_match.h"
#include "gmock/gmock.h"
#include "grpcpp/client_context.h"
#include "grpcpp/create_channel.h"
#include "gtest/gtest.h"
#include "proto/draco_codec.h"
#include "proto/match_conversion.h"
#include "proto/sha256.h"
#include "ridgeline/v1/feature_service.grpc.pb.h"
#include "tests/fixtures/analytic_fixtures.h"
#include "tests/server/request_builders.h"
#include "tests/server/server_process.h"

namespace ridgeline {
namespace {

using ::testing::HasSubstr;

constexpr int64_t kMaxUploadBytes = 4 << 20;

std::string Encode(const MeshArrays& mesh, DracoMethod method,
                   std::optional<int> bits = std::nullopt) {
  DracoEncodeOptions options;
  options.method = method;
  options.quantization_bits = bits;
  absl::StatusOr<std::string> encoded = EncodeDracoMesh(mesh, options);
  EXPECT_TRUE(encoded.ok()) << encoded.status();
  return encoded.ok() ? *encoded : std::string();
}

std::string NoTimings(const MatchReport& report) {
  ResultJsonOptions options;
  options.include_timings = false;
  return MatchReportToJson(report, options);
}

// The in-process answer for what the server decodes.
std::string LocalJson(const std::string& a, const std::string& b) {
  absl::StatusOr<MeshArrays> ma = DecodeDracoMesh(a);
  absl::StatusOr<MeshArrays> mb = DecodeDracoMesh(b);
  EXPECT_TRUE(ma.ok() && mb.ok());
  absl::StatusOr<MatchReport> local = DetectAndMatch(
      *ma, DetectOptions{}, *mb, DetectOptions{}, MatchOptions{});
  EXPECT_TRUE(local.ok()) << local.status();
  return local.ok() ? NoTimings(*local) : std::string();
}

class MatchServiceTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    absl::StatusOr<ServerProcess> server = ServerProcess::Start(
        {"--max_upload_bytes=" + std::to_string(kMaxUploadBytes),
         "--max_vertices=20000"});
    ASSERT_TRUE(server.ok()) << server.status();
    server_ = new ServerProcess(std::move(*server));
  }
  static void TearDownTestSuite() {
    if (server_ != nullptr) {
      EXPECT_EQ(server_->Terminate(), 0);
    }
    delete server_;
    server_ = nullptr;
  }
  std::unique_ptr<FeatureClient> Client() {
    ConnectionOptions c;
    c.target = server_->target();
    absl::StatusOr<std::unique_ptr<FeatureClient>> client =
        FeatureClient::Connect(c);
    EXPECT_TRUE(client.ok());
    return std::move(*client);
  }

  static ServerProcess* server_;
};

ServerProcess* MatchServiceTest::server_ = nullptr;

TEST_F(MatchServiceTest, RemoteEqualsLocal) {
  auto client = Client();
  struct Pair {
    Fixture a, b;
  };
  const std::vector<Pair> pairs = {
      {Cube(4), Cube(9)},
      {PlateWithHole(32), PlateWithHole(64)},
      {BoxWithCylinder(32), Cube(4)},  // Mostly unmatched: removals, reasons.
  };
  for (const Pair& p : pairs) {
    for (DracoMethod method :
         {DracoMethod::kSequential, DracoMethod::kEdgebreaker}) {
      for (std::optional<int> bits :
           {std::optional<int>(), std::optional<int>(14)}) {
        SCOPED_TRACE(p.a.name + " vs " + p.b.name);
        const std::string a = Encode(p.a.mesh, method, bits);
        const std::string b = Encode(p.b.mesh, method, bits);
        MatchCall call;
        call.chunk_bytes = 4096;  // Many chunks of each mesh.
        absl::StatusOr<MatchReport> remote = client->Match(a, b, call);
        ASSERT_TRUE(remote.ok()) << remote.status();
        EXPECT_EQ(NoTimings(*remote), LocalJson(a, b));
        // Ids are the input's whatever the coding: lossless edgebreaker gives
        // exactly the in-process result on the original arrays.
        if (!bits) {
          absl::StatusOr<MatchReport> original =
              DetectAndMatch(p.a.mesh, DetectOptions{}, p.b.mesh,
                             DetectOptions{}, MatchOptions{});
          ASSERT_TRUE(original.ok());
          EXPECT_EQ(NoTimings(*remote), NoTimings(*original));
        }
      }
    }
  }
}

TEST_F(MatchServiceTest, ParametersReachBothMeshesAndTheMatching) {
  auto client = Client();
  const std::string a = Encode(Cube(4).mesh, DracoMethod::kSequential);
  const std::string b = Encode(Cube(9).mesh, DracoMethod::kSequential);
  MatchCall call;
  call.parameters_a.set_face_angle_upper_deg(50);
  call.parameters_b.set_short_length_edges(3);
  call.match_parameters.set_curve_tolerance_rel(0.125);
  absl::StatusOr<MatchReport> remote = client->Match(a, b, call);
  ASSERT_TRUE(remote.ok()) << remote.status();
  EXPECT_EQ(remote->detection_a.options.face_angle_upper_deg, 50);
  EXPECT_EQ(remote->detection_a.options.short_length_edges, 6);
  EXPECT_EQ(remote->detection_b.options.short_length_edges, 3);
  EXPECT_EQ(remote->match.options.curve_tolerance_rel, 0.125);
  EXPECT_EQ(remote->match.options.corner_tolerance_rel, 0.5);
  EXPECT_EQ(remote->match.curves.size(), 12u);
  EXPECT_EQ(remote->match.corners.size(), 8u);
}

// A hand-built Match stream: sends `requests`, reads everything.
grpc::Status RawMatch(const std::string& target,
                      const std::vector<v1::MatchRequest>& requests) {
  auto stub = v1::FeatureService::NewStub(
      grpc::CreateChannel(target, grpc::InsecureChannelCredentials()));
  grpc::ClientContext context;
  context.set_deadline(std::chrono::system_clock::now() +
                       std::chrono::seconds(30));
  auto stream = stub->Match(&context);
  for (const v1::MatchRequest& r : requests) {
    if (!stream->Write(r)) break;
  }
  stream->WritesDone();
  v1::MatchResponse response;
  while (stream->Read(&response)) {
  }
  return stream->Finish();
}

// The header for meshes `a` and `b`, with their digests.
v1::MatchRequest Header(const std::string& a, const std::string& b) {
  v1::MatchRequest r = MatchHeaderOf(a.size(), b.size());
  r.mutable_header()->mutable_mesh_a()->set_sha256(Sha256Digest(a));
  r.mutable_header()->mutable_mesh_b()->set_sha256(Sha256Digest(b));
  return r;
}

TEST_F(MatchServiceTest, BadInputGetsItsExactCode) {
  const std::string a = Encode(Cube(3).mesh, DracoMethod::kSequential);
  const std::string b = Encode(Cube(5).mesh, DracoMethod::kSequential);
  const std::string garbage(b.size(), '\x5a');
  struct Case {
    std::string name;
    std::vector<v1::MatchRequest> requests;
    grpc::StatusCode code;
    std::string message_part;
  };
  std::vector<Case> cases;
  cases.push_back({"no header",
                   {ChunkA(a)},
                   grpc::StatusCode::INVALID_ARGUMENT,
                   "first message must be a header"});
  cases.push_back({"truncated b",
                   {Header(a, b), ChunkA(a), ChunkB(b.substr(0, 10))},
                   grpc::StatusCode::INVALID_ARGUMENT,
                   "mesh b: truncated upload"});
  cases.push_back({"past a's size",
                   {Header(a, b), ChunkA(a), ChunkA("x")},
                   grpc::StatusCode::INVALID_ARGUMENT,
                   "mesh a: the chunks exceed"});
  {
    v1::MatchRequest h = Header(a, garbage);
    h.mutable_header()->mutable_mesh_b()->clear_sha256();
    cases.push_back({"random bytes for b",
                     {h, ChunkA(a), ChunkB(garbage)},
                     grpc::StatusCode::INVALID_ARGUMENT,
                     "mesh b: "});
  }
  {
    v1::MatchRequest h = Header(a, b);
    h.mutable_header()->mutable_mesh_a()->set_sha256(Sha256Digest(b));
    cases.push_back({"sha mismatch on a",
                     {h, ChunkA(a), ChunkB(b)},
                     grpc::StatusCode::INVALID_ARGUMENT,
                     "mesh a: the mesh bytes"});
  }
  {
    v1::MatchRequest h = Header(a, b);
    h.mutable_header()->mutable_mesh_b()->set_total_bytes(kMaxUploadBytes + 1);
    cases.push_back({"oversize b",
                     {h},
                     grpc::StatusCode::RESOURCE_EXHAUSTED,
                     "--max_upload_bytes"});
  }
  {
    v1::MatchRequest h = Header(a, b);
    h.mutable_header()->mutable_parameters()->set_curve_tolerance_rel(-1);
    cases.push_back({"bad match parameter",
                     {h, ChunkA(a), ChunkB(b)},
                     grpc::StatusCode::INVALID_ARGUMENT,
                     "curve_tolerance_rel"});
  }
  {
    v1::MatchRequest h = Header(a, b);
    h.mutable_header()
        ->mutable_mesh_a()
        ->mutable_parameters()
        ->set_face_angle_lower_deg(90);
    cases.push_back({"bad detection parameter",
                     {h, ChunkA(a), ChunkB(b)},
                     grpc::StatusCode::INVALID_ARGUMENT,
                     "mesh a: "});
  }
  {
    v1::MatchRequest h = Header(a, b);
    h.mutable_header()->set_encoding(v1::MESH_ENCODING_UNSPECIFIED);
    cases.push_back({"no encoding",
                     {h, ChunkA(a), ChunkB(b)},
                     grpc::StatusCode::INVALID_ARGUMENT,
                     "unsupported encoding"});
  }
  {
    const std::string big =
        Encode(Cube(60).mesh, DracoMethod::kSequential);  // 21602 vertices.
    ASSERT_LT(static_cast<int64_t>(big.size()), kMaxUploadBytes);
    cases.push_back({"b over the vertex cap",
                     {Header(a, big), ChunkA(a), ChunkB(big)},
                     grpc::StatusCode::RESOURCE_EXHAUSTED,
                     "mesh b: "});
  }
  for (const Case& c : cases) {
    SCOPED_TRACE(c.name);
    const grpc::Status s = RawMatch(server_->target(), c.requests);
    EXPECT_EQ(s.error_code(), c.code) << s.error_message();
    EXPECT_THAT(s.error_message(), HasSubstr(c.message_part));
  }
  // The server is still fine, and a good Match (interleaved chunks) works.
  const grpc::Status good =
      RawMatch(server_->target(), {Header(a, b), ChunkB(b.substr(0, 100)),
                                   ChunkA(a), ChunkB(b.substr(100))});
  EXPECT_TRUE(good.ok()) << good.error_message();
  EXPECT_THAT(server_->Log(), HasSubstr("event=match"));
}

// Auth comes first, as for Detect: no token, no decode.
TEST(MatchServiceAuthTest, MatchWithoutTheTokenIsUnauthenticated) {
  const std::string dir = MakeTempDir("match_token");
  const std::string token_file = dir + "/token";
  std::string ignored;
  ASSERT_EQ(
      RunProcess({"/bin/sh", "-c", "printf s3cret > " + token_file}, &ignored),
      0);
  absl::StatusOr<ServerProcess> server =
      ServerProcess::Start({"--token_file=" + token_file});
  ASSERT_TRUE(server.ok()) << server.status();
  const std::string a = Encode(Cube(2).mesh, DracoMethod::kSequential);
  const grpc::Status refused =
      RawMatch(server->target(), {Header(a, a), ChunkA(a), ChunkB(a)});
  EXPECT_EQ(refused.error_code(), grpc::StatusCode::UNAUTHENTICATED);
  ConnectionOptions c;
  c.target = server->target();
  c.token = "s3cret";
  auto client = FeatureClient::Connect(c);
  ASSERT_TRUE(client.ok());
  EXPECT_TRUE((*client)->Match(a, a, MatchCall{}).ok());
  EXPECT_EQ(server->Terminate(), 0);
}

TEST_F(MatchServiceTest, CliRemoteEqualsLocal) {
  const std::string dir = MakeTempDir("match_cli");
  const std::string data = RIDGELINE_TEST_DATA_DIR;
  const std::string a = data + "/abc_00000006.obj";
  const std::string b = data + "/abc_00000006_onshape_meters.stl";
  std::string out, err;
  ASSERT_EQ(RunProcess({ClientBinary(), "match", a, b, "--scale-b=1000",
                        "--local=1", "--timings=false", "-o", dir + "/l.json"},
                       &out, &err),
            0)
      << err;
  EXPECT_THAT(err, HasSubstr("matched"));
  ASSERT_EQ(
      RunProcess({ClientBinary(), "match", a, b, "--scale-b=1000", "--server",
                  server_->target(), "--timings=false", "-o", dir + "/r.json"},
                 &out, &err),
      0)
      << err;
  std::string local, remote;
  ASSERT_EQ(RunProcess({"/bin/cat", dir + "/l.json"}, &local), 0);
  ASSERT_EQ(RunProcess({"/bin/cat", dir + "/r.json"}, &remote), 0);
  EXPECT_FALSE(local.empty());
  EXPECT_EQ(local, remote);
  EXPECT_THAT(local, HasSubstr("\"matched_curves\""));
  // Both modes at once, or neither, is a usage error.
  EXPECT_EQ(RunProcess({ClientBinary(), "match", a, b}, &out, &err), 2);
}

}  // namespace
}  // namespace ridgeline
