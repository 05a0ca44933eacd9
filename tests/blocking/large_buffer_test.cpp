// Big buffers handed from one vector to the next (large_buffer.h).
#include "unbolt/gpu/large_buffer.h"

#include <gtest/gtest.h>

#include <cstdint>

namespace unbolt::gpu {
namespace {

constexpr std::size_t kBigCount = std::size_t(24) << 20;  // 24 MiB of bytes: a huge block

TEST(LargeBuffer, AFreedBlockServesTheNextVectorOfASimilarSize)
{
    releaseReusedBlocks();
    const std::size_t reusesBefore = reusedBlocks().reuses;
    const std::uint8_t* first = nullptr;
    {
        LargeVector<std::uint8_t> buffer(kBigCount);
        buffer.back() = 7;
        first = buffer.data();
    }
    EXPECT_GE(reusedBlocks().keptBytes, kBigCount);
    {
        LargeVector<std::uint8_t> smaller(kBigCount * 3 / 4);  // a block at most twice as big fits
        EXPECT_EQ(smaller.data(), first);
        EXPECT_EQ(reusedBlocks().reuses, reusesBefore + 1);
        EXPECT_EQ(reusedBlocks().keptBytes, 0u);
        LargeVector<std::uint8_t> another(kBigCount);  // none kept now: a fresh one
        EXPECT_NE(another.data(), first);
    }
    // The block given back whole: the full-size request fits it again.
    {
        LargeVector<std::uint8_t> again(kBigCount);
        EXPECT_EQ(reusedBlocks().reuses, reusesBefore + 2);
    }
    releaseReusedBlocks();
    EXPECT_EQ(reusedBlocks().keptBytes, 0u);
}

TEST(LargeBuffer, KeepsNoMoreThanItsCapAndNothingMuchBiggerThanAsked)
{
    releaseReusedBlocks();
    EXPECT_GT(reusedBlocks().capBytes, 0u);
    {
        LargeVector<std::uint8_t> big(kBigCount * 4);
    }
    const std::size_t reuses = reusedBlocks().reuses;
    {
        LargeVector<std::uint8_t> small(kBigCount);  // a quarter of the kept block: not taken
        EXPECT_EQ(reusedBlocks().reuses, reuses);
    }
    EXPECT_LE(reusedBlocks().keptBytes, reusedBlocks().capBytes);
    releaseReusedBlocks();
}

TEST(LargeBuffer, SmallVectorsUseTheOrdinaryAllocator)
{
    releaseReusedBlocks();
    {
        LargeVector<double> small(1000);
        small[999] = 1.0;
    }
    EXPECT_EQ(reusedBlocks().keptBytes, 0u);
}

}  // namespace
}  // namespace unbolt::gpu
