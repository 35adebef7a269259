// Ridgeline's rules switched off by name (DetectParameters.rules_off, the
// CLI's --rules_off) against a real server: a rule off over the wire gives
// what DetectOptions with that rule off gives in process, the result says
// which rules ran, an unknown name is refused with the names it could have
// been, and a request that names none runs every rule. The rules are taken
// from DetectOptions::RuleFields(), so a new rule is tested here unedited.
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_join.h"
#include "client/feature_client.h"
#include "client/result_json.h"
#include "core/detect.h"
#include "core/mesh_file_reader.h"
#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "proto/draco_codec.h"
#include "tests/server/server_process.h"

namespace ridgeline {
namespace {

using ::testing::HasSubstr;
using ::testing::StartsWith;

// A real CAD mesh (tests/data/README.md) on which several rules change the
// features: its creases are shallow and its fillets coarse.
const std::string kMesh = std::string(RIDGELINE_TEST_DATA_DIR) + "/block.off";

std::string Json(const DetectionResult& result) {
  ResultJsonOptions options;
  options.include_timings = false;
  return DetectionResultToJson(result, options);
}

std::string ReadAll(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

class ServiceRulesTest : public ::testing::Test {
 protected:
  void SetUp() override {
    absl::StatusOr<ServerProcess> started =
        ServerProcess::Start({"--workers=2"});
    ASSERT_TRUE(started.ok()) << started.status();
    server_.emplace(*std::move(started));
    ConnectionOptions connection;
    connection.target = server_->target();
    absl::StatusOr<std::unique_ptr<FeatureClient>> client =
        FeatureClient::Connect(connection);
    ASSERT_TRUE(client.ok()) << client.status();
    client_ = *std::move(client);
    absl::StatusOr<MeshArrays> mesh = ReadMeshFile(kMesh);
    ASSERT_TRUE(mesh.ok()) << mesh.status();
    mesh_ = *std::move(mesh);
    absl::StatusOr<std::string> encoded = EncodeDracoMesh(mesh_, {});
    ASSERT_TRUE(encoded.ok()) << encoded.status();
    encoded_ = *std::move(encoded);
  }
  void TearDown() override {
    if (server_.has_value()) {
      EXPECT_EQ(server_->Terminate(), 0);
    }
  }

  // The mesh detected on the server with `rules_off` switched off.
  absl::StatusOr<DetectionResult> Remote(
      const std::vector<std::string>& rules_off) {
    DetectCall call;
    call.deadline = absl::Seconds(120);
    for (const std::string& name : rules_off) {
      call.parameters.add_rules_off(name);
    }
    return client_->Detect(encoded_, call);
  }
  std::string LocalJson(const DetectOptions& options) {
    absl::StatusOr<DetectionResult> local = DetectFeatures(mesh_, options);
    EXPECT_TRUE(local.ok()) << local.status();
    return local.ok() ? Json(*local) : "";
  }

  std::optional<ServerProcess> server_;
  std::unique_ptr<FeatureClient> client_;
  MeshArrays mesh_;
  std::string encoded_;
};

TEST_F(ServiceRulesTest, EachRuleOffOverTheWireIsThatRuleOffInProcess) {
  const std::string defaults = LocalJson(DetectOptions{});
  int rules_that_change_the_mesh = 0;
  for (const DetectOptions::NamedRule& rule : DetectOptions::RuleFields()) {
    SCOPED_TRACE(rule.name);
    DetectOptions off;
    off.rules.*rule.field = false;
    const std::string local = LocalJson(off);
    if (local != defaults) ++rules_that_change_the_mesh;
    absl::StatusOr<DetectionResult> remote = Remote({rule.name});
    ASSERT_TRUE(remote.ok()) << remote.status();
    EXPECT_EQ(Json(*remote), local);
    // The summary echoes what ran.
    EXPECT_FALSE(remote->options.rules.*rule.field);
    EXPECT_TRUE(remote->options.adaptive_rules);
  }
  // Were the rules ignored on the way, the remote results would all be the
  // defaults: on this mesh that would show.
  EXPECT_GT(rules_that_change_the_mesh, 0);

  std::vector<std::string> all;
  for (const auto& rule : DetectOptions::RuleFields()) all.push_back(rule.name);
  DetectOptions none;
  none.rules = DetectOptions::RulesOff();
  absl::StatusOr<DetectionResult> remote = Remote(all);
  ASSERT_TRUE(remote.ok()) << remote.status();
  EXPECT_EQ(Json(*remote), LocalJson(none));
}

TEST_F(ServiceRulesTest, NoRuleNamedRunsEveryRule) {
  absl::StatusOr<DetectionResult> remote = Remote({});
  ASSERT_TRUE(remote.ok()) << remote.status();
  EXPECT_TRUE(remote->options == DetectOptions{});
  const std::string json = Json(*remote);
  EXPECT_EQ(json, LocalJson(DetectOptions{}));
  EXPECT_THAT(json, HasSubstr("\"rules_off\": []"));
  for (const auto& rule : DetectOptions::RuleFields()) {
    EXPECT_THAT(json, HasSubstr(absl::StrCat("\"", rule.name, "\": true")));
  }
}

TEST_F(ServiceRulesTest, AnUnknownRuleIsRefusedNamingItAndTheKnownOnes) {
  absl::StatusOr<DetectionResult> refused =
      Remote({"second_look", "crease_gap"});
  ASSERT_FALSE(refused.ok());
  EXPECT_EQ(refused.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(refused.status().message(),
              HasSubstr("rules_off: unknown detector rule \"crease_gap\""));
  for (const auto& rule : DetectOptions::RuleFields()) {
    EXPECT_THAT(refused.status().message(), HasSubstr(rule.name));
  }
  // In a Match, the message says which mesh asked for it.
  MatchCall call;
  call.deadline = absl::Seconds(120);
  call.parameters_b.add_rules_off("no_such_rule");
  absl::StatusOr<MatchReport> match = client_->Match(encoded_, encoded_, call);
  ASSERT_FALSE(match.ok());
  EXPECT_EQ(match.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(std::string(match.status().message()),
              StartsWith("mesh b: rules_off: unknown detector rule"));
}

// The CLI: a batch of two, remote and --local, gives the same bytes with the
// rules off and says so; match too; an unknown rule is a usage error.
TEST_F(ServiceRulesTest, CliRulesOffRemoteEqualsLocal) {
  const std::string dir = MakeTempDir("ridgeline_rules_");
  const std::string fandisk =
      std::string(RIDGELINE_TEST_DATA_DIR) + "/fandisk.off";
  const std::vector<std::string> off = {"crisp_seeds", "second_look"};
  const std::string flag = "--rules_off=" + absl::StrJoin(off, ",");
  std::string out, err;
  for (const char* where : {"remote", "local"}) {
    std::vector<std::string> args = {
        ClientBinary(), "detect",         flag, "--jobs=2", "--timings=false",
        "--out-dir",    dir + "/" + where};
    if (std::string(where) == "local") {
      args.push_back("--local");
    } else {
      args.insert(args.end(), {"--server", server_->target()});
    }
    args.insert(args.end(), {kMesh, fandisk});
    ASSERT_EQ(RunProcess(args, &out, &err), 0) << out << err;
  }
  for (const std::string stem : {"block", "fandisk"}) {
    const std::string remote = ReadAll(dir + "/remote/" + stem + ".json");
    EXPECT_EQ(remote, ReadAll(dir + "/local/" + stem + ".json")) << stem;
    EXPECT_THAT(remote,
                HasSubstr("\"rules_off\": [\"crisp_seeds\", \"second_look\"]"));
    EXPECT_THAT(remote, HasSubstr("\"second_look\": false"));
    EXPECT_THAT(remote, HasSubstr("\"crease_gaps\": true"));
  }

  for (const char* where : {"remote", "local"}) {
    std::vector<std::string> args = {
        ClientBinary(), "match",
        kMesh,          kMesh,
        flag,           "--timings=false",
        "-o",           dir + "/" + where + "_match.json"};
    if (std::string(where) == "local") {
      args.push_back("--local");
    } else {
      args.insert(args.end(), {"--server", server_->target()});
    }
    ASSERT_EQ(RunProcess(args, &out, &err), 0) << err;
  }
  const std::string match = ReadAll(dir + "/remote_match.json");
  EXPECT_EQ(match, ReadAll(dir + "/local_match.json"));
  EXPECT_THAT(match, HasSubstr("\"second_look\": false"));

  for (const char* command : {"detect", "match"}) {
    std::vector<std::string> args = {ClientBinary(),
                                     command,
                                     "--server",
                                     server_->target(),
                                     "--rules_off=crisp_seeds,crease_gap",
                                     "-o",
                                     dir + "/refused.json",
                                     kMesh};
    if (std::string(command) == "match") args.push_back(kMesh);
    EXPECT_EQ(RunProcess(args, &out, &err), 2) << command;
  }
  EXPECT_THAT(err, HasSubstr(absl::StrCat(
                       "--rules_off: unknown detector rule \"crease_gap\"; "
                       "rules: ",
                       DetectOptions::RuleFields()[0].name)));
  EXPECT_TRUE(ReadAll(dir + "/refused.json").empty());
}

}  // namespace
}  // namespace ridgeline
