// Which backend computes blocking: the CPU always, CUDA where it was built and a device answers.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

namespace unbolt::gpu {

enum class Backend { Cpu, Cuda };
enum class BackendRequest { Auto, Cpu, Cuda };

std::optional<BackendRequest> parseBackendRequest(std::string_view text);  // auto|cpu|cuda
const char* backendName(Backend backend);

struct CudaDeviceInfo {
    bool available = false;
    std::string name;
    int computeMajor = 0;
    int computeMinor = 0;
    std::size_t totalMemory = 0;
    std::size_t freeMemory = 0;
    std::string problem;  // why it is not available, in one line
};

// True when this build contains the CUDA backend.
bool cudaBackendBuilt();

// Asks the CUDA runtime for device 0 (cheap after the first call).
CudaDeviceInfo queryCudaDevice();

struct BackendChoice {
    Backend backend = Backend::Cpu;
    std::string notice;  // one line when the request could not be honoured, else empty
};

// Auto and Cuda pick CUDA when a usable device answers and fall back to the CPU with a notice.
BackendChoice chooseBackend(BackendRequest request);

}  // namespace unbolt::gpu
