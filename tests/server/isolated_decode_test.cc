// Decoding in a child process (server/isolated_decode.h): the same arrays
// and errors as DecodeDracoMesh in process, and a child that crashes,
// hangs, fails or answers garbage (tests/server/fake_draco_decoder.cc, a
// real process) costs one decode, never the caller.
#include "server/isolated_decode.h"

#include <signal.h>
#include <unistd.h>

#include <string>

#include "absl/strings/match.h"
#include "absl/time/clock.h"
#include "client/feature_client.h"
#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "proto/draco_codec.h"
#include "proto/draco_reply.h"
#include "tests/fixtures/analytic_fixtures.h"
#include "tests/server/server_process.h"

namespace ridgeline {
namespace {

using ::testing::HasSubstr;

MeshArrays Tetrahedron() {
  MeshArrays mesh;
  mesh.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  mesh.triangles = {{0, 2, 1}, {0, 1, 3}, {1, 2, 3}, {0, 3, 2}};
  return mesh;
}

std::string Encode(const MeshArrays& mesh, DracoMethod method) {
  DracoEncodeOptions options;
  options.method = method;
  absl::StatusOr<std::string> encoded = EncodeDracoMesh(mesh, options);
  EXPECT_TRUE(encoded.ok()) << encoded.status();
  return encoded.ok() ? *encoded : std::string();
}

IsolatedDecodeOptions Options(const std::string& decoder) {
  IsolatedDecodeOptions options;
  options.decoder_path = decoder;
  options.max_vertices = 1 << 20;
  options.max_faces = 1 << 21;
  return options;
}

// The fake decoder under the name that picks its behaviour.
std::string Fake(const std::string& mode) {
  static const std::string dir = MakeTempDir("fake_decoders");
  const std::string path = dir + "/" + mode;
  if (access(path.c_str(), X_OK) != 0) {
    EXPECT_EQ(symlink(RIDGELINE_FAKE_DRACO_DECODER, path.c_str()), 0);
  }
  return path;
}

TEST(IsolatedDecodeTest, SameArraysAsInProcess) {
  const MeshArrays box = BoxWithCylinder(24).mesh;
  for (DracoMethod method :
       {DracoMethod::kEdgebreaker, DracoMethod::kSequential}) {
    const std::string encoded = Encode(box, method);
    absl::StatusOr<MeshArrays> here = DecodeDracoMesh(encoded);
    absl::StatusOr<MeshArrays> there =
        DecodeDracoMeshIsolated(encoded, Options(RIDGELINE_DRACO_DECODER));
    ASSERT_TRUE(here.ok()) << here.status();
    ASSERT_TRUE(there.ok()) << there.status();
    EXPECT_EQ(there->positions, here->positions);
    EXPECT_EQ(there->triangles, here->triangles);
    EXPECT_EQ(there->positions, box.positions);
    EXPECT_EQ(there->triangles, box.triangles);
  }
}

TEST(IsolatedDecodeTest, SameErrorsAsInProcess) {
  const std::string good = Encode(Tetrahedron(), DracoMethod::kSequential);
  for (const std::string& bad :
       {std::string("not draco at all"), good.substr(0, good.size() - 9)}) {
    const absl::Status here = DecodeDracoMesh(bad).status();
    const absl::Status there =
        DecodeDracoMeshIsolated(bad, Options(RIDGELINE_DRACO_DECODER)).status();
    EXPECT_FALSE(here.ok());
    EXPECT_EQ(there, here);
  }
}

TEST(IsolatedDecodeTest, ACrashIsAnErrorAndTheNextDecodeWorks) {
  const std::string tetra = Encode(Tetrahedron(), DracoMethod::kSequential);
  const std::string cube = Encode(Cube(2).mesh, DracoMethod::kSequential);
  const absl::Status crashed =
      DecodeDracoMeshIsolated(tetra, Options(Fake("crash"))).status();
  EXPECT_EQ(crashed.code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(crashed.message(),
              HasSubstr("the decoder crashed on it (signal 11"));
  absl::StatusOr<MeshArrays> next =
      DecodeDracoMeshIsolated(cube, Options(Fake("crash")));
  ASSERT_TRUE(next.ok()) << next.status();
  EXPECT_EQ(next->triangles, Cube(2).mesh.triangles);
}

TEST(IsolatedDecodeTest, AHangingChildIsKilledAtTheDeadline) {
  const std::string tetra = Encode(Tetrahedron(), DracoMethod::kSequential);
  const absl::Time start = absl::Now();
  StopToken deadline(start + absl::Milliseconds(300));
  IsolatedDecodeOptions options = Options(Fake("hang"));
  options.stop = &deadline;
  const absl::Status late = DecodeDracoMeshIsolated(tetra, options).status();
  EXPECT_EQ(late.code(), absl::StatusCode::kDeadlineExceeded) << late;
  EXPECT_THAT(late.message(), HasSubstr("while decoding the mesh"));
  EXPECT_LT(absl::Now() - start, absl::Seconds(5));

  StopToken cancel;
  cancel.RequestStop();
  options.stop = &cancel;
  EXPECT_EQ(DecodeDracoMeshIsolated(tetra, options).status().code(),
            absl::StatusCode::kCancelled);

  options.stop = nullptr;
  options.time_limit = absl::Milliseconds(200);
  const absl::Status limit = DecodeDracoMeshIsolated(tetra, options).status();
  EXPECT_EQ(limit.code(), absl::StatusCode::kDeadlineExceeded) << limit;
  EXPECT_THAT(limit.message(), HasSubstr("the decoder was killed"));
}

TEST(IsolatedDecodeTest, BadRepliesAndExitsAreRefused) {
  const std::string tetra = Encode(Tetrahedron(), DracoMethod::kSequential);
  struct Case {
    std::string mode;
    std::string message_part;
  };
  for (const Case& c : {Case{"garbage", "face 0 uses vertex 4 of 4"},
                        Case{"short", "malformed decoder reply"},
                        Case{"fail", "failed on it (exit status 7)"},
                        Case{"flood", "longer than the"}}) {
    IsolatedDecodeOptions options = Options(Fake(c.mode));
    options.max_vertices = 100;
    options.max_faces = 200;
    const absl::Status status =
        DecodeDracoMeshIsolated(tetra, options).status();
    EXPECT_EQ(status.code(), absl::StatusCode::kInvalidArgument) << c.mode;
    EXPECT_THAT(status.message(), HasSubstr(c.message_part)) << c.mode;
  }
}

TEST(IsolatedDecodeTest, AMeshOverTheCapsIsNamedBeforeItIsRead) {
  const std::string box =
      Encode(BoxWithCylinder(24).mesh, DracoMethod::kEdgebreaker);
  IsolatedDecodeOptions options = Options(RIDGELINE_DRACO_DECODER);
  options.max_vertices = 10;
  const absl::Status vertices = DecodeDracoMeshIsolated(box, options).status();
  EXPECT_EQ(vertices.code(), absl::StatusCode::kResourceExhausted);
  EXPECT_THAT(vertices.message(), HasSubstr("at most 10 (--max_vertices)"));
  options = Options(RIDGELINE_DRACO_DECODER);
  options.max_faces = 10;
  EXPECT_THAT(DecodeDracoMeshIsolated(box, options).status().message(),
              HasSubstr("at most 10 (--max_faces)"));
}

TEST(IsolatedDecodeTest, AMissingDecoderIsNamed) {
  const std::string missing = MakeTempDir("no_decoder") + "/nothing";
  const absl::Status status =
      DecodeDracoMeshIsolated("DRACO", Options(missing)).status();
  EXPECT_EQ(status.code(), absl::StatusCode::kInternal);
  EXPECT_THAT(status.message(), HasSubstr(missing));
  EXPECT_EQ(CheckDracoDecoder(missing).code(),
            absl::StatusCode::kFailedPrecondition);
  EXPECT_TRUE(CheckDracoDecoder(RIDGELINE_DRACO_DECODER).ok());
}

// The server end to end: a decoder crash fails that request only.
TEST(IsolatedDecodeTest, TheServerSurvivesADecoderCrash) {
  absl::StatusOr<ServerProcess> server =
      ServerProcess::Start({"--draco_decoder=" + Fake("crash")});
  ASSERT_TRUE(server.ok()) << server.status();
  ConnectionOptions connection;
  connection.target = server->target();
  auto client = FeatureClient::Connect(connection);
  ASSERT_TRUE(client.ok()) << client.status();
  DetectCall call;
  call.deadline = absl::Seconds(30);
  const absl::Status crashed =
      (*client)
          ->Detect(Encode(Tetrahedron(), DracoMethod::kSequential), call)
          .status();
  EXPECT_EQ(crashed.code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(crashed.message(), HasSubstr("the decoder crashed on it"));
  absl::StatusOr<DetectionResult> next = (*client)->Detect(
      Encode(BoxWithCylinder(24).mesh, DracoMethod::kEdgebreaker), call);
  ASSERT_TRUE(next.ok()) << next.status();
  EXPECT_FALSE(next->edges.empty());
  EXPECT_EQ(kill(server->pid(), 0), 0);
}

TEST(IsolatedDecodeTest, TheServerRefusesToStartWithoutItsDecoder) {
  const std::string missing = MakeTempDir("no_decoder") + "/nothing";
  absl::StatusOr<ServerProcess> server =
      ServerProcess::Start({"--draco_decoder=" + missing});
  EXPECT_FALSE(server.ok());
}

TEST(DracoReplyTest, RefusesWhatNoDecoderSends) {
  const std::string reply = EncodeDracoReply(Tetrahedron());
  EXPECT_TRUE(ParseDracoReply(reply, 4, 4).ok());
  EXPECT_THAT(ParseDracoReply(reply, 3, 4).status().message(),
              HasSubstr("exceed the caps"));
  EXPECT_THAT(ParseDracoReply(reply + "x", 4, 4).status().message(),
              HasSubstr("where the counts need"));
  EXPECT_THAT(ParseDracoReply("RLDRACO2", 4, 4).status().message(),
              HasSubstr("no header"));
  const std::string unauthenticated =
      EncodeDracoReply(absl::UnauthenticatedError("trust me"));
  EXPECT_THAT(ParseDracoReply(unauthenticated, 4, 4).status().message(),
              HasSubstr("error code 16"));
  const absl::Status error = absl::InvalidArgumentError("bad mesh");
  EXPECT_EQ(ParseDracoReply(EncodeDracoReply(error), 4, 4).status(), error);
}

}  // namespace
}  // namespace ridgeline
