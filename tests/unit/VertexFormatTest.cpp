// Vertex formats: strides, offsets and attribute locations, without a GL context.
#include "gfx/VertexFormat.h"

#include <gtest/gtest.h>

using namespace gfx;

TEST(VertexFormat, StridesAndOffsets) {
  VertexFormat f;
  f.add<float>(3).add<float>(2);
  ASSERT_EQ(f.size(), 2u);
  EXPECT_EQ(f.attributes()[0].offset, 0u);
  EXPECT_EQ(f.attributes()[1].offset, 12u);
  EXPECT_EQ(f.stride(), 20u);
}

TEST(VertexFormat, TheReportsInstanceFormatIs20Bytes) {
  VertexFormat inst;
  inst.add<float>(3).add<float>(1).add<float>(1);
  EXPECT_EQ(inst.stride(), 20u);
  EXPECT_EQ(inst.attributes()[2].offset, 16u);
}

TEST(VertexFormat, SmallTypesStayFourByteAligned) {
  VertexFormat f;
  f.add<std::uint8_t>(3, true).add<std::uint16_t>(1).addInteger<std::uint32_t>(1);
  EXPECT_EQ(f.attributes()[0].bytes(), 3u);
  EXPECT_TRUE(f.attributes()[0].normalized);
  EXPECT_EQ(f.attributes()[1].offset, 4u);
  EXPECT_EQ(f.attributes()[2].offset, 8u);
  EXPECT_TRUE(f.attributes()[2].integer);
  EXPECT_EQ(f.stride(), 12u);
}

TEST(VertexFormat, RejectsBadComponentCounts) {
  VertexFormat f;
  EXPECT_THROW(f.add<float>(0), std::invalid_argument);
  EXPECT_THROW(f.add<float>(5), std::invalid_argument);
  EXPECT_THROW(f.add(AttribType::Float, 1, false, true), std::invalid_argument);
}

TEST(VertexFormat, InstanceAttributesFollowVertexAttributesWithDivisorOne) {
  VertexFormat v, i;
  v.add<float>(3).add<float>(2);
  i.add<float>(3).add<float>(1).add<float>(1);
  auto b = layoutAttributes(v, &i);
  ASSERT_EQ(b.size(), 5u);
  for (unsigned k = 0; k < 5; ++k) EXPECT_EQ(b[k].location, k);
  EXPECT_EQ(b[0].divisor, 0u);
  EXPECT_EQ(b[1].divisor, 0u);
  EXPECT_EQ(b[1].stride, 20u);
  for (int k = 2; k < 5; ++k) {
    EXPECT_EQ(b[k].divisor, 1u);
    EXPECT_EQ(b[k].stream, 1);
    EXPECT_EQ(b[k].stride, 20u);
  }
  EXPECT_EQ(b[4].attribute.offset, 16u);
  EXPECT_EQ(layoutAttributes(v, nullptr).size(), 2u);
}
