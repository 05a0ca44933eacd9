// Backend selection and the CUDA device query when CUDA is not built in.
#include "unbolt/gpu/backend.h"

namespace unbolt::gpu {

std::optional<BackendRequest> parseBackendRequest(std::string_view text)
{
    if (text == "auto")
        return BackendRequest::Auto;
    if (text == "cpu")
        return BackendRequest::Cpu;
    if (text == "cuda")
        return BackendRequest::Cuda;
    return std::nullopt;
}

const char* backendName(Backend backend)
{
    return backend == Backend::Cuda ? "cuda" : "cpu";
}

#ifndef UNBOLT_HAVE_CUDA
bool cudaBackendBuilt()
{
    return false;
}

CudaDeviceInfo queryCudaDevice()
{
    CudaDeviceInfo info;
    info.problem = "this build of Unbolt has no CUDA backend";
    return info;
}
#endif

BackendChoice chooseBackend(BackendRequest request)
{
    BackendChoice choice;
    if (request == BackendRequest::Cpu)
        return choice;
    const CudaDeviceInfo device = queryCudaDevice();
    if (device.available) {
        choice.backend = Backend::Cuda;
        return choice;
    }
    if (request == BackendRequest::Cuda || cudaBackendBuilt())
        choice.notice = "CUDA backend unavailable (" + device.problem + "); using the CPU backend";
    return choice;
}

}  // namespace unbolt::gpu
