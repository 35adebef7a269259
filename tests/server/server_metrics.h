#ifndef RIDGELINE_TESTS_SERVER_SERVER_METRICS_H_
#define RIDGELINE_TESTS_SERVER_SERVER_METRICS_H_

#include <map>
#include <string>

#include "tests/server/server_process.h"

namespace ridgeline {

// What a test reads of a real server beyond its rpcs: the numbers of its
// startup line and the Prometheus metrics it serves (--metrics_port=0).
// The gauges are the server's own state (calls in flight, queued jobs, the
// drain), so a test can wait for the event it needs instead of sleeping.

// The integer after `key=` in the server's startup line, or -1.
int LoggedNumber(const ServerProcess& server, const std::string& key);

// GET http://127.0.0.1:port/path with a plain socket: the body, or "".
std::string HttpGet(int port, const std::string& path);

// Sample name with labels (as exposed) -> value.
std::map<std::string, double> Samples(const std::string& exposition);

// Polls /metrics on `port` until `sample` reads `value`; returns the last
// value read (-1 if the sample was never there). A hang guard of 60 s ends
// the wait for an event that never comes, so the test fails instead of
// hanging; a working server gets there in milliseconds.
double AwaitSample(int port, const std::string& sample, double value);

}  // namespace ridgeline

#endif  // RIDGELINE_TESTS_SERVER_SERVER_METRICS_H_
