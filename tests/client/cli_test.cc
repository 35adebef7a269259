// The ridgeline CLI as a user meets it: the real binary run as a process
// (and a real server where the bug was about talking to one).
#include <sys/stat.h>

#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "absl/strings/escaping.h"
#include "absl/strings/match.h"
#include "absl/strings/str_cat.h"
#include "core/detect_options.h"
#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "proto/sha256.h"
#include "tests/server/server_process.h"

namespace ridgeline {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;

const std::string kData = RIDGELINE_TEST_DATA_DIR;

std::string ReadAll(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

bool Exists(const std::string& path) {
  struct stat st;
  return stat(path.c_str(), &st) == 0;
}

struct CliRun {
  int code;
  std::string out, err;
};

CliRun Cli(const std::vector<std::string>& args) {
  std::vector<std::string> argv = {ClientBinary()};
  argv.insert(argv.end(), args.begin(), args.end());
  CliRun r;
  r.code = RunProcess(argv, &r.out, &r.err);
  return r;
}

std::string CopyMesh(const std::string& dir, const std::string& name,
                     const std::string& source = "block.off") {
  const std::string path = dir + "/" + name;
  std::ofstream(path, std::ios::binary) << ReadAll(kData + "/" + source);
  return path;
}

TEST(CliTest, HelpExitsZeroWithRealUsage) {
  for (const std::vector<std::string>& args :
       std::vector<std::vector<std::string>>{
           {"--help"}, {"-h"}, {"--helpfull"}, {"help"}}) {
    const CliRun r = Cli(args);
    EXPECT_EQ(r.code, 0) << args[0];
    EXPECT_THAT(r.out, HasSubstr("ridgeline detect --server HOST:PORT"))
        << args[0];
    EXPECT_THAT(r.out + r.err, Not(HasSubstr("No flags matched")));
  }
  for (const char* command : {"detect", "match", "health"}) {
    const CliRun help = Cli({"help", command});
    EXPECT_EQ(help.code, 0) << command;
    EXPECT_THAT(help.out, HasSubstr("--server=VALUE")) << command;
    EXPECT_EQ(Cli({command, "--help"}).out, help.out) << command;
  }
  EXPECT_THAT(Cli({"help", "detect"}).out,
              HasSubstr("--out_dir=VALUE  (default .)"));
  EXPECT_EQ(Cli({"help", "nonsense"}).code, 2);
  // The names --rules_off takes come from the detector's own list.
  for (const char* command : {"detect", "match"}) {
    const std::string out = Cli({"help", command}).out;
    EXPECT_THAT(out, HasSubstr("--rules_off=VALUE")) << command;
    for (const DetectOptions::NamedRule& rule : DetectOptions::RuleFields()) {
      EXPECT_THAT(out, HasSubstr(absl::StrCat(" ", rule.name))) << command;
    }
  }
}

TEST(CliTest, VersionPrintsTheProjectVersion) {
  const CliRun r = Cli({"--version"});
  EXPECT_EQ(r.code, 0);
  EXPECT_EQ(r.out, absl::StrCat("ridgeline ", RIDGELINE_VERSION, "\n"));
}

TEST(CliTest, UsageErrorsExitTwo) {
  const CliRun unknown = Cli({"detect", "--local", "--no_such_flag", "x.off"});
  EXPECT_EQ(unknown.code, 2);
  EXPECT_THAT(unknown.err, HasSubstr("unknown flag --no_such_flag"));
  EXPECT_EQ(Cli({"detect", "--jobs"}).code, 2);
  const CliRun bad = Cli({"detect", "--local", "--jobs=many", "x.off"});
  EXPECT_EQ(bad.code, 2);
  EXPECT_THAT(bad.err, HasSubstr("--jobs=many"));
  EXPECT_EQ(Cli({}).code, 2);
  EXPECT_EQ(Cli({"frobnicate"}).code, 2);
  EXPECT_EQ(Cli({"match", "--local", "a.off"}).code, 2);
  // A failed mesh is not a usage error.
  EXPECT_EQ(
      Cli({"detect", "--local", "--progress=false", "/nonexistent.off"}).code,
      1);
}

TEST(CliTest, MatchLocalIsASwitchThatLeavesOutputAlone) {
  const std::string dir = MakeTempDir("ridgeline_cli_match_");
  const std::string mesh = CopyMesh(dir, "a.off");
  const CliRun r = Cli({"match", mesh, mesh, "--local", "-o", dir + "/m.json"});
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_THAT(ReadAll(dir + "/m.json"), HasSubstr("\"matched_corners\""));
}

TEST(CliTest, SameStemInputsAreRefusedBeforeAnyWork) {
  const std::string dir = MakeTempDir("ridgeline_cli_stem_");
  mkdir((dir + "/a").c_str(), 0755);
  mkdir((dir + "/b").c_str(), 0755);
  const std::string a = CopyMesh(dir, "a/part.off");
  const std::string b = CopyMesh(dir, "b/part.off", "fandisk.off");
  const CliRun r =
      Cli({"detect", "--local", "--jobs=2", "--out_dir", dir + "/out", a, b});
  EXPECT_EQ(r.code, 2);
  EXPECT_THAT(r.err, HasSubstr(a + " and " + b + " would both write"));
  EXPECT_FALSE(Exists(dir + "/out/part.json"));
  EXPECT_EQ(r.out, "");  // Nothing was detected.
  EXPECT_EQ(Cli({"detect", "--local", "--out_dir", dir + "/out", a, a}).code,
            2);
}

TEST(CliTest, OutputFolderIsMadeOrRefusedBeforeAnyWork) {
  const std::string dir = MakeTempDir("ridgeline_cli_folder_");
  const std::string mesh = CopyMesh(dir, "part.off");
  const CliRun made =
      Cli({"detect", "--local", "--out_dir", dir + "/new/deeper", mesh});
  EXPECT_EQ(made.code, 0) << made.err;
  EXPECT_TRUE(Exists(dir + "/new/deeper/part.json"));
  // A folder under a regular file can never be made.
  const CliRun refused =
      Cli({"detect", "--local", "--out_dir", mesh + "/out", mesh});
  EXPECT_EQ(refused.code, 3);
  EXPECT_THAT(refused.err, HasSubstr("cannot create output folder"));
  EXPECT_EQ(refused.out, "");
  EXPECT_THAT(refused.err, Not(HasSubstr("UNAVAILABLE")));
}

TEST(CliTest, LocalWriteFailureIsNotRetryableAndExitsThree) {
  const std::string dir = MakeTempDir("ridgeline_cli_write_");
  const std::string mesh = CopyMesh(dir, "part.off");
  mkdir((dir + "/taken.json").c_str(), 0755);  // -o names a folder.
  const CliRun r = Cli({"detect", "--local", "--progress=false", mesh, "-o",
                        dir + "/taken.json"});
  EXPECT_EQ(r.code, 3);
  EXPECT_THAT(r.out, HasSubstr("FAILED_PRECONDITION: cannot write " + dir +
                               "/taken.json"));
  EXPECT_THAT(r.out, HasSubstr("WRITE_FAILED"));
  EXPECT_THAT(r.out, Not(HasSubstr("UNAVAILABLE")));
}

TEST(CliTest, DashReadsStandardInputWithItsFormat) {
  const std::string dir = MakeTempDir("ridgeline_cli_stdin_");
  const std::string mesh = CopyMesh(dir, "part.off");
  std::string out, err;
  const int code = RunProcess(
      {"/bin/sh", "-c",
       absl::StrCat(ClientBinary(), " detect --local - --input-format off ",
                    "--timings=false -o ", dir, "/in.json < ", mesh)},
      &out, &err);
  EXPECT_EQ(code, 0) << err;
  const std::string json = ReadAll(dir + "/in.json");
  EXPECT_THAT(json, HasSubstr("\"file\": \"-\""));
  EXPECT_THAT(json,
              HasSubstr(absl::BytesToHexString(Sha256Digest(ReadAll(mesh)))));
  ASSERT_EQ(Cli({"detect", "--local", "--timings=false", mesh, "-o",
                 dir + "/file.json"})
                .code,
            0);
  std::string from_file = ReadAll(dir + "/file.json");
  from_file.replace(from_file.find(mesh), mesh.size(), "-");
  EXPECT_EQ(json, from_file);
  const CliRun no_format = Cli({"detect", "--local", "-"});
  EXPECT_EQ(no_format.code, 2);
  EXPECT_THAT(no_format.err, HasSubstr("--input_format"));
}

TEST(CliTest, UnsupportedTypeMessageListsDraco) {
  const std::string dir = MakeTempDir("ridgeline_cli_type_");
  const std::string path = dir + "/mesh.txt";
  std::ofstream(path) << "not a mesh\n";
  const CliRun r = Cli({"detect", "--local", "--progress=false", path});
  EXPECT_EQ(r.code, 1);
  EXPECT_THAT(
      r.out,
      HasSubstr(
          "unsupported file type 'txt' (read: .obj, .off, .ply, .stl, .drc"));
}

TEST(CliTest, RetriesAreReportedAndADeadServerFailsFast) {
  const std::string dir = MakeTempDir("ridgeline_cli_retry_");
  std::vector<std::string> args = {
      "detect",        "--server",         "127.0.0.1:1",
      "--retries=2",   "--progress=false", "--summary",
      dir + "/s.json", "--out_dir",        dir};
  for (const char* name : {"a.off", "b.off", "c.off"})
    args.push_back(CopyMesh(dir, name));
  const CliRun r = Cli(args);
  EXPECT_EQ(r.code, 1);
  EXPECT_THAT(r.err, HasSubstr("attempt 1 failed (UNAVAILABLE"));
  EXPECT_THAT(r.err, HasSubstr("attempt 2 failed"));
  EXPECT_THAT(r.err, HasSubstr("no server answered after 3 attempts"));
  EXPECT_THAT(r.out, HasSubstr("3 attempts"));
  const std::string summary = ReadAll(dir + "/s.json");
  // The first file used its retries; the others tried once each.
  EXPECT_THAT(summary, HasSubstr("\"attempts\": 5"));  // The total.
  EXPECT_THAT(r.out, HasSubstr("attempts"));           // The table's column.
}

TEST(CliTest, ResultsCarryTheirSourceAndTheServerSeesTheRequestId) {
  absl::StatusOr<ServerProcess> server = ServerProcess::Start();
  ASSERT_TRUE(server.ok()) << server.status();
  const std::string dir = MakeTempDir("ridgeline_cli_source_");
  const std::string mesh = CopyMesh(dir, "part.off");
  const CliRun r = Cli({"detect", "--server", server->target(),
                        "--progress=false", mesh, "-o", dir + "/r.json"});
  ASSERT_EQ(r.code, 0) << r.err;
  const std::string json = ReadAll(dir + "/r.json");
  EXPECT_THAT(json, HasSubstr(absl::StrCat("\"ridgeline_version\": \"",
                                           RIDGELINE_VERSION)));
  EXPECT_THAT(json,
              HasSubstr(absl::BytesToHexString(Sha256Digest(ReadAll(mesh)))));
  const size_t at = json.find("\"request_id\": \"part.off-");
  ASSERT_NE(at, std::string::npos);
  const std::string id =
      json.substr(at + 15, std::string("part.off-12345678").size());
  EXPECT_THAT(server->Log(), HasSubstr(id));
  EXPECT_THAT(json, HasSubstr("\"patches\": {"));
  // match names its calls the same way.
  const std::string pair = CopyMesh(dir, "pair.off");
  EXPECT_THAT(server->Log(), Not(HasSubstr("pair.off")));
  ASSERT_EQ(Cli({"match", pair, pair, "--server", server->target(), "-o",
                 dir + "/m.json"})
                .code,
            0);
  EXPECT_THAT(server->Log(), HasSubstr("request_id=\"pair.off-"));
}

TEST(CliTest, SummaryHasRowsAndTotalsInJsonAndCsv) {
  const std::string dir = MakeTempDir("ridgeline_cli_summary_");
  const std::string a = CopyMesh(dir, "a.off");
  const std::string missing = dir + "/missing.off";
  for (const char* name : {"s.json", "s.csv"}) {
    const CliRun r = Cli({"detect", "--local", "--progress=false", "--summary",
                          dir + "/sum/" + name, "--out_dir", dir, a, missing});
    EXPECT_EQ(r.code, 1);
  }
  const std::string json = ReadAll(dir + "/sum/s.json");
  EXPECT_THAT(json, HasSubstr("\"status\": \"OK\""));
  EXPECT_THAT(json, HasSubstr("\"status\": \"NOT_FOUND\""));
  EXPECT_THAT(json, HasSubstr("\"ok\": 1"));
  EXPECT_THAT(json, HasSubstr("\"failed\": 1"));
  const std::string csv = ReadAll(dir + "/sum/s.csv");
  EXPECT_THAT(csv, HasSubstr("file,status,message,vertices"));
  EXPECT_THAT(csv, HasSubstr(a + ",OK,,2132,4272,"));
  EXPECT_THAT(csv, HasSubstr("TOTAL,1 of 2 OK,,2132,4272,"));
  EXPECT_EQ(Cli({"detect", "--local", "--summary", dir + "/s.txt", a}).code, 2);
}

TEST(CliTest, RenderDrawsAMeshAndRefusesAResultOfAnotherMesh) {
  const std::string dir = MakeTempDir("ridgeline_cli_render_");
  const std::string mesh = CopyMesh(dir, "part.off");
  const CliRun drawn =
      Cli({"render", mesh, "-o", dir + "/pics/part.png", "--views", "iso,top"});
  EXPECT_EQ(drawn.code, 0) << drawn.err;
  EXPECT_EQ(ReadAll(dir + "/pics/part.png").substr(1, 3), "PNG");
  const std::string other = CopyMesh(dir, "other.off", "fandisk.off");
  ASSERT_EQ(Cli({"detect", "--local", "--progress=false", other, "-o",
                 dir + "/other.json"})
                .code,
            0);
  const CliRun wrong = Cli(
      {"render", mesh, "--result", dir + "/other.json", "-o", dir + "/x.png"});
  EXPECT_EQ(wrong.code, 1);
  EXPECT_THAT(wrong.err, HasSubstr("not for this mesh"));
  EXPECT_EQ(Cli({"render", mesh, "-o", dir + "/x.gif"}).code, 2);
  EXPECT_EQ(Cli({"render", mesh, "-o", dir + "/x.png", "--views", "up"}).code,
            2);
}

}  // namespace
}  // namespace ridgeline
