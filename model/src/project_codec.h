// Compact binary encodings of the project's structured values (part lists, motions, the
// computed sequence) for the project file. Decoding checks every length against the bytes it
// has and throws CodecError, so a damaged blob never reads past its end.
#pragma once

#include "unbolt/model/planner.h"

#include <cstdint>
#include <cstring>
#include <span>
#include <stdexcept>
#include <vector>

namespace unbolt::model::codec {

class CodecError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

class ByteWriter {
public:
    template <typename T>
    void put(const T& value)
    {
        const auto* p = reinterpret_cast<const std::uint8_t*>(&value);
        m_bytes.insert(m_bytes.end(), p, p + sizeof(T));
    }
    void putParts(const std::vector<std::uint32_t>& parts);
    void putString(const std::string& text);
    void putMotion(const Motion& motion);
    const std::vector<std::uint8_t>& bytes() const { return m_bytes; }

private:
    std::vector<std::uint8_t> m_bytes;
};

class ByteReader {
public:
    explicit ByteReader(std::span<const std::uint8_t> bytes) : m_bytes(bytes) {}
    template <typename T>
    T take()
    {
        if (m_bytes.size() - m_offset < sizeof(T))
            throw CodecError("truncated value");
        T value;
        std::memcpy(static_cast<void*>(&value), m_bytes.data() + m_offset, sizeof(T));
        m_offset += sizeof(T);
        return value;
    }
    // A count of items of at least `itemSize` bytes each that the remaining bytes can hold.
    std::size_t takeCount(std::size_t itemSize);
    std::vector<std::uint32_t> takeParts();
    std::string takeString();
    Motion takeMotion();
    bool atEnd() const { return m_offset == m_bytes.size(); }
    void expectEnd() const;

private:
    std::span<const std::uint8_t> m_bytes;
    std::size_t m_offset = 0;
};

std::vector<std::uint8_t> encodeParts(const std::vector<std::uint32_t>& parts);
// Decodes a part list and checks each index against `partCount` and that it is sorted.
std::vector<std::uint32_t> decodeParts(std::span<const std::uint8_t> bytes, std::size_t partCount);

std::vector<std::uint8_t> encodeMotion(const Motion& motion);
Motion decodeMotion(std::span<const std::uint8_t> bytes);

std::vector<std::uint8_t> encodePlan(const PlanResult& plan);
PlanResult decodePlan(std::span<const std::uint8_t> bytes, std::size_t partCount);

}  // namespace unbolt::model::codec
