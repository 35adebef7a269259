// TLS, mTLS and bearer tokens against a real server process. Certificates
// are made fresh by the openssl tool in a temp dir.
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>

#include "absl/strings/match.h"
#include "absl/strings/str_split.h"
#include "client/feature_client.h"
#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "proto/draco_codec.h"
#include "tests/fixtures/analytic_fixtures.h"
#include "tests/server/raw_detect.h"
#include "tests/server/server_process.h"

namespace ridgeline {
namespace {

using ::testing::HasSubstr;

std::string ReadAll(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// A CA and two certificates it signs: "server" (for 127.0.0.1/localhost)
// and "client" (client auth).
class Certificates {
 public:
  Certificates() : dir_(MakeTempDir("ridgeline_tls_")) {
    const std::string d = dir_;
    const std::string key =
        "-newkey ec -pkeyopt ec_paramgen_curve:prime256v1 -nodes";
    std::ofstream(d + "/server.ext")
        << "subjectAltName=DNS:localhost,IP:127.0.0.1\n"
           "extendedKeyUsage=serverAuth\n";
    std::ofstream(d + "/client.ext") << "extendedKeyUsage=clientAuth\n";
    const std::string script =
        "cd " + d + " && (" + "openssl req -x509 " + key +
        " -keyout ca.key -out ca.pem -days 2 "
        "-subj /CN=RidgelineTestCA && "
        "openssl req " +
        key +
        " -keyout server.key -out server.csr "
        "-subj /CN=localhost && "
        "openssl x509 -req -in server.csr -CA ca.pem -CAkey ca.key "
        "-CAcreateserial -out server.pem -days 2 -extfile server.ext && "
        "openssl req " +
        key +
        " -keyout client.key -out client.csr "
        "-subj /CN=client && "
        "openssl x509 -req -in client.csr -CA ca.pem -CAkey ca.key "
        "-CAcreateserial -out client.pem -days 2 -extfile client.ext && "
        "echo s3cret-token > token) > openssl.log 2>&1";
    ok_ = std::system(script.c_str()) == 0;
  }
  bool ok() const { return ok_; }
  std::string path(const std::string& name) const { return dir_ + "/" + name; }
  std::string pem(const std::string& name) const { return ReadAll(path(name)); }

 private:
  std::string dir_;
  bool ok_ = false;
};

absl::StatusOr<DetectionResult> DetectSmall(const ConnectionOptions& c) {
  auto client = FeatureClient::Connect(c);
  if (!client.ok()) return client.status();
  DetectCall call;
  call.deadline = absl::Seconds(10);
  call.request_id = c.token.empty() ? "no-token" : "token-" + c.token;
  return (*client)->Detect(*EncodeDracoMesh(Cube(2).mesh, {}), call);
}

TEST(ServiceSecurityTest, TlsWithBearerToken) {
  Certificates certs;
  ASSERT_TRUE(certs.ok()) << certs.pem("openssl.log");
  absl::StatusOr<ServerProcess> server =
      ServerProcess::Start({"--tls_cert=" + certs.path("server.pem"),
                            "--tls_key=" + certs.path("server.key"),
                            "--token_file=" + certs.path("token")});
  ASSERT_TRUE(server.ok()) << server.status();

  ConnectionOptions c;
  c.target = server->target();
  c.tls = true;
  c.ca_pem = certs.pem("ca.pem");
  c.token = "s3cret-token";
  absl::StatusOr<DetectionResult> ok = DetectSmall(c);
  EXPECT_TRUE(ok.ok()) << ok.status() << server->Log();

  c.token = "";
  EXPECT_EQ(DetectSmall(c).status().code(), absl::StatusCode::kUnauthenticated);
  c.token = "wrong";
  const absl::Status wrong = DetectSmall(c).status();
  EXPECT_EQ(wrong.code(), absl::StatusCode::kUnauthenticated);
  EXPECT_THAT(wrong.message(), ::testing::Not(HasSubstr("s3cret")));

  ConnectionOptions plain;
  plain.target = server->target();
  plain.token = "s3cret-token";
  EXPECT_EQ(DetectSmall(plain).status().code(), absl::StatusCode::kUnavailable);

  // The CLI with the same settings.
  std::string out;
  EXPECT_EQ(RunProcess({ClientBinary(), "health", "--server", server->target(),
                        "--ca", certs.path("ca.pem")},
                       &out),
            0);
  EXPECT_THAT(out, HasSubstr("SERVING"));
  const std::string drc = certs.path("cube.drc");
  std::ofstream(drc, std::ios::binary) << *EncodeDracoMesh(Cube(3).mesh, {});
  EXPECT_EQ(
      RunProcess({ClientBinary(), "detect", "--server", server->target(),
                  "--tls", "--ca", certs.path("ca.pem"), "--token-file",
                  certs.path("token"), "-o", certs.path("cube.json"), drc},
                 &out),
      0)
      << out;
  EXPECT_THAT(ReadAll(certs.path("cube.json")), HasSubstr("\"feature_edges\""));

  EXPECT_EQ(server->Terminate(), 0);
  // A rejected call is rejected before any decode work: nothing decoded.
  for (absl::string_view line : absl::StrSplit(server->Log(), '\n')) {
    if (absl::StrContains(line, "status=UNAUTHENTICATED")) {
      EXPECT_THAT(std::string(line), ::testing::Not(HasSubstr("vertices=")));
      EXPECT_THAT(std::string(line), HasSubstr("bytes=0"));
    }
  }
}

TEST(ServiceSecurityTest, MutualTlsRequiresAClientCertificate) {
  Certificates certs;
  ASSERT_TRUE(certs.ok()) << certs.pem("openssl.log");
  absl::StatusOr<ServerProcess> server =
      ServerProcess::Start({"--tls_cert=" + certs.path("server.pem"),
                            "--tls_key=" + certs.path("server.key"),
                            "--client_ca=" + certs.path("ca.pem")});
  ASSERT_TRUE(server.ok()) << server.status();

  ConnectionOptions c;
  c.target = server->target();
  c.tls = true;
  c.ca_pem = certs.pem("ca.pem");
  EXPECT_EQ(DetectSmall(c).status().code(), absl::StatusCode::kUnavailable);
  c.cert_pem = certs.pem("client.pem");
  c.key_pem = certs.pem("client.key");
  absl::StatusOr<DetectionResult> ok = DetectSmall(c);
  EXPECT_TRUE(ok.ok()) << ok.status();
  std::string out;
  EXPECT_EQ(
      RunProcess({ClientBinary(), "health", "--server", server->target(),
                  "--ca", certs.path("ca.pem"), "--cert",
                  certs.path("client.pem"), "--key", certs.path("client.key")},
                 &out),
      0)
      << out;
  EXPECT_EQ(server->Terminate(), 0);
}

}  // namespace
}  // namespace ridgeline
