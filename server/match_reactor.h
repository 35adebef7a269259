#ifndef RIDGELINE_SERVER_MATCH_REACTOR_H_
#define RIDGELINE_SERVER_MATCH_REACTOR_H_

#include "grpcpp/server_context.h"
#include "grpcpp/support/server_callback.h"
#include "ridgeline/v1/feature_service.grpc.pb.h"
#include "server/live_call.h"

namespace ridgeline {

// The reactor of one Match call (feature_service.proto, rpc Match): the
// same life as a Detect call (draining and auth checked first, one
// admission slot, upload deadline watched by the service, work on the
// worker pool, one log line), with two uploads (`chunk_a`, `chunk_b`) and
// RunMatchJob as its work. Deletes itself when gRPC is done with it.
grpc::ServerBidiReactor<v1::MatchRequest, v1::MatchResponse>* NewMatchReactor(
    grpc::CallbackServerContext* context, const CallServices& services);

}  // namespace ridgeline

#endif  // RIDGELINE_SERVER_MATCH_REACTOR_H_
