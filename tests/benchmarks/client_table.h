#ifndef RIDGELINE_TESTS_BENCHMARKS_CLIENT_TABLE_H_
#define RIDGELINE_TESTS_BENCHMARKS_CLIENT_TABLE_H_

// ridgeline-bench's small-mesh throughput: how many 10k-triangle Detect
// requests per second the server completes with 1, 2 and 8 concurrent
// clients, against the same work (RunDetectJob) on one thread in process.
//
// Why it is measured this way (each point was a misreading once):
// - The clients run in a child process, so the server's CPU per request is
//   its own: in one process the clients' protobuf, digest and result
//   assembly (about an eighth of the process's CPU) were charged to it.
// - The in-process baseline and the client runs alternate in short rounds
//   and every ratio is taken within a round: on a shared machine the CPU
//   this process gets moves by 2-4x within seconds, and a baseline
//   measured once before all the client runs compared different machines.
// - The load-immune figure is CPU per request: the server's (every thread
//   of this process, gRPC's included) over the in-process job's. On two
//   free cores 8 clients reach 2 x single-thread divided by that ratio, so
//   the 80% target is a ratio of at most 1.25. The rate ratio is printed
//   too; it also needs two cores nobody else wants, and Linux's autogroup
//   scheduler gives this whole session one share however many threads it
//   runs, so on a busy machine it reads about half of what it would.

#include <string>
#include <utility>
#include <vector>

namespace ridgeline {

struct ClientRate {
  int clients = 0;  // 0: the in-process baseline.
  double per_second = 0;
  double server_cpu_per_request = 0;  // This process's CPU seconds.
  double server_cores = 0;            // This process's CPU / wall.
  double client_cores = 0;            // The clients' process's CPU / wall.
};

struct ClientTable {
  size_t triangles = 0;
  // Round r's baseline, then its runs with 1, 2 and 8 clients.
  std::vector<std::vector<ClientRate>> rounds;
};

// `rounds` rounds against the server at `target` (in this process, so its
// CPU is this process's); `self` is this binary, run again as the clients.
ClientTable MeasureClientTable(const std::string& self,
                               const std::string& target, int rounds);

// The table (markdown, stdout): medians over the rounds.
void PrintClientTable(const ClientTable& table);

// The 8-client target lines; true when the load-immune one is met.
bool PrintClientTargets(const ClientTable& table);

// The child side: `spec` is "TARGET,CLIENTS,MILLISECONDS". Connects and
// warms up every client, prints "ready", runs back-to-back Detect calls for
// that long, then prints "DONE FAILED CPU_SECONDS WALL_SECONDS".
int ClientsChild(const std::string& spec);

}  // namespace ridgeline

#endif  // RIDGELINE_TESTS_BENCHMARKS_CLIENT_TABLE_H_
