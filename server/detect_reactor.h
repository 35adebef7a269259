#ifndef RIDGELINE_SERVER_DETECT_REACTOR_H_
#define RIDGELINE_SERVER_DETECT_REACTOR_H_

#include "grpcpp/server_context.h"
#include "grpcpp/support/server_callback.h"
#include "ridgeline/v1/feature_service.grpc.pb.h"
#include "server/live_call.h"

namespace ridgeline {

// The reactor of one Detect call (feature_service.proto, rpc Detect): a
// StreamingCall (server/streaming_call.h) whose upload is one header and
// the Draco chunks, and whose job is RunDetectJob. Deletes itself when gRPC
// is done with it.
grpc::ServerBidiReactor<v1::DetectRequest, v1::DetectResponse>*
NewDetectReactor(grpc::CallbackServerContext* context,
                 const CallServices& services);

}  // namespace ridgeline

#endif  // RIDGELINE_SERVER_DETECT_REACTOR_H_
