#include "tests/server/server_metrics.h"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <chrono>
#include <regex>
#include <thread>

#include "absl/strings/numbers.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_split.h"

namespace ridgeline {

int LoggedNumber(const ServerProcess& server, const std::string& key) {
  std::smatch m;
  const std::string log = server.Log();
  if (!std::regex_search(log, m, std::regex(" " + key + "=(-?[0-9]+)"))) {
    return -1;
  }
  return std::stoi(m[1]);
}

std::string HttpGet(int port, const std::string& path) {
  const int fd = socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_port = htons(static_cast<uint16_t>(port));
  addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  std::string response;
  if (connect(fd, reinterpret_cast<sockaddr*>(&addr), sizeof(addr)) == 0) {
    const std::string request =
        absl::StrCat("GET ", path, " HTTP/1.0\r\nHost: 127.0.0.1\r\n\r\n");
    if (write(fd, request.data(), request.size()) ==
        static_cast<ssize_t>(request.size())) {
      char buffer[65536];
      for (ssize_t n; (n = read(fd, buffer, sizeof(buffer))) > 0;) {
        response.append(buffer, n);
      }
    }
  }
  close(fd);
  const size_t body = response.find("\r\n\r\n");
  return body == std::string::npos ? "" : response.substr(body + 4);
}

std::map<std::string, double> Samples(const std::string& exposition) {
  std::map<std::string, double> samples;
  for (absl::string_view line : absl::StrSplit(exposition, '\n')) {
    if (line.empty() || line[0] == '#') continue;
    const size_t space = line.rfind(' ');
    double value = 0;
    if (space != absl::string_view::npos &&
        absl::SimpleAtod(line.substr(space + 1), &value)) {
      samples[std::string(line.substr(0, space))] = value;
    }
  }
  return samples;
}

double AwaitSample(int port, const std::string& sample, double value) {
  const auto give_up =
      std::chrono::steady_clock::now() + std::chrono::seconds(60);
  double seen = -1;
  for (bool first = true;
       seen != value && std::chrono::steady_clock::now() < give_up;
       first = false) {
    if (!first) std::this_thread::sleep_for(std::chrono::milliseconds(20));
    const std::map<std::string, double> s = Samples(HttpGet(port, "/metrics"));
    seen = s.count(sample) ? s.at(sample) : -1;
  }
  return seen;
}

}  // namespace ridgeline
