// The CUDA device query: detects a missing driver or device so callers fall back to the CPU.
#include "unbolt/gpu/backend.h"

#include <cuda_runtime.h>

#include <mutex>

namespace unbolt::gpu {

bool cudaBackendBuilt()
{
    return true;
}

CudaDeviceInfo queryCudaDevice()
{
    static std::once_flag once;
    static CudaDeviceInfo info;
    std::call_once(once, [] {
        int count = 0;
        cudaError_t status = cudaGetDeviceCount(&count);
        if (status != cudaSuccess) {
            info.problem = cudaGetErrorString(status);
            cudaGetLastError();
            return;
        }
        if (count == 0) {
            info.problem = "no CUDA device";
            return;
        }
        cudaDeviceProp properties{};
        status = cudaGetDeviceProperties(&properties, 0);
        if (status == cudaSuccess)
            status = cudaMemGetInfo(&info.freeMemory, &info.totalMemory);
        if (status != cudaSuccess) {
            info.problem = cudaGetErrorString(status);
            cudaGetLastError();
            return;
        }
        info.name = properties.name;
        info.computeMajor = properties.major;
        info.computeMinor = properties.minor;
        info.available = true;
    });
    return info;
}

}  // namespace unbolt::gpu
