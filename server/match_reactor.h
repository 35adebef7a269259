#ifndef RIDGELINE_SERVER_MATCH_REACTOR_H_
#define RIDGELINE_SERVER_MATCH_REACTOR_H_

#include "grpcpp/server_context.h"
#include "grpcpp/support/server_callback.h"
#include "ridgeline/v1/feature_service.grpc.pb.h"
#include "server/live_call.h"

namespace ridgeline {

// The reactor of one Match call (feature_service.proto, rpc Match): a
// StreamingCall (server/streaming_call.h), the same life as a Detect call,
// with two uploads (`chunk_a`, `chunk_b`) and RunMatchJob as its job.
// Deletes itself when gRPC is done with it.
grpc::ServerBidiReactor<v1::MatchRequest, v1::MatchResponse>* NewMatchReactor(
    grpc::CallbackServerContext* context, const CallServices& services);

}  // namespace ridgeline

#endif  // RIDGELINE_SERVER_MATCH_REACTOR_H_
