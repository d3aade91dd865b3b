// Vertex attributes as glVertexAttribPointer describes them (§10.3): component types and their
// conversions (§10.3.8 / §2.3.5.1: unsigned normalized c / (2^b - 1), signed normalized
// max(c / (2^(b-1) - 1), -1)), size 1..4 with (0, 0, 0, 1) for the missing components,
// stride and offset, the current value of a disabled array, and the draw call's validation.
#include <cstring>
#include <limits>

#include "test_raster_helpers.hpp"

namespace rt {
namespace {

template <class T>
std::span<const std::byte> bytesOf(const std::vector<T>& v) {
  return std::as_bytes(std::span<const T>(v));
}

vec4 fetch(const VertexArray& va, uint32_t vertex, int attrib) {
  VertexIn in;
  va.fetch(vertex, in);
  EXPECT_EQ(in.vertexID, vertex);
  return in[attrib];
}

void expectVec(vec4 got, vec4 want, const std::string& what) {
  for (int c = 0; c < 4; ++c) {
    if (std::isnan(want[c])) {
      EXPECT_TRUE(std::isnan(got[c])) << what << " component " << c;
    } else {
      EXPECT_EQ(got[c], want[c]) << what << " component " << c;
      EXPECT_EQ(std::signbit(got[c]), std::signbit(want[c])) << what << " component " << c << " sign";
    }
  }
}

TEST(VertexArray, UnsignedByte) {
  const std::vector<uint8_t> data = {0, 255, 128, 51, 7, 200, 1, 254};
  VertexArray va;
  va.setAttrib(1, VertexAttribPointer{bytesOf(data), 4, AttribType::UnsignedByte, true});
  expectVec(fetch(va, 0, 1), vec4(0.0f, 1.0f, 128.0f / 255.0f, 0.2f), "normalized vertex 0");
  expectVec(fetch(va, 1, 1), vec4(7.0f / 255.0f, 200.0f / 255.0f, 1.0f / 255.0f, 254.0f / 255.0f), "normalized vertex 1");
  va.setAttrib(1, VertexAttribPointer{bytesOf(data), 4, AttribType::UnsignedByte, false});
  expectVec(fetch(va, 1, 1), vec4(7, 200, 1, 254), "unnormalized");
}

TEST(VertexArray, SignedByte) {
  const std::vector<int8_t> data = {-128, -127, 0, 127, -5, 7, 64, -64};
  VertexArray va;
  va.setAttrib(0, VertexAttribPointer{bytesOf(data), 4, AttribType::Byte, true});
  expectVec(fetch(va, 0, 0), vec4(-1, -1, 0, 1), "normalized: -128 clamps to -1");
  expectVec(fetch(va, 1, 0), vec4(-5.0f / 127.0f, 7.0f / 127.0f, 64.0f / 127.0f, -64.0f / 127.0f), "normalized");
  va.setAttrib(0, VertexAttribPointer{bytesOf(data), 4, AttribType::Byte, false});
  expectVec(fetch(va, 0, 0), vec4(-128, -127, 0, 127), "unnormalized");
}

TEST(VertexArray, ShortsAndUnsignedShorts) {
  const std::vector<int16_t> s = {-32768, -32767, 16384, 32767};
  const std::vector<uint16_t> us = {0, 65535, 257, 1};
  VertexArray va;
  va.setAttrib(2, VertexAttribPointer{bytesOf(s), 4, AttribType::Short, true});
  va.setAttrib(3, VertexAttribPointer{bytesOf(us), 4, AttribType::UnsignedShort, true});
  expectVec(fetch(va, 0, 2), vec4(-1, -1, 16384.0f / 32767.0f, 1), "short normalized");
  expectVec(fetch(va, 0, 3), vec4(0, 1, 257.0f / 65535.0f, 1.0f / 65535.0f), "ushort normalized");
  va.setAttrib(2, VertexAttribPointer{bytesOf(s), 4, AttribType::Short, false});
  va.setAttrib(3, VertexAttribPointer{bytesOf(us), 4, AttribType::UnsignedShort, false});
  expectVec(fetch(va, 0, 2), vec4(-32768, -32767, 16384, 32767), "short");
  expectVec(fetch(va, 0, 3), vec4(0, 65535, 257, 1), "ushort");
}

TEST(VertexArray, IntsUnsignedIntsAndFixed) {
  const std::vector<int32_t> i = {123456789, -7, 0, 2147483647, std::numeric_limits<int32_t>::min(), -2147483647, 1, -1};
  const std::vector<uint32_t> u = {0, 4294967295u, 2147483648u, 3};
  const std::vector<int32_t> fx = {65536, -32768, 98304, 1};
  VertexArray va;
  va.setAttrib(0, VertexAttribPointer{bytesOf(i), 4, AttribType::Int, false});
  expectVec(fetch(va, 0, 0), vec4(123456789.0f, -7, 0, 2147483648.0f), "int (float rounding of big values)");
  va.setAttrib(0, VertexAttribPointer{bytesOf(i), 4, AttribType::Int, true});
  expectVec(fetch(va, 0, 0), vec4(float(123456789.0 / 2147483647.0), float(-7.0 / 2147483647.0), 0, 1), "int normalized");
  expectVec(fetch(va, 1, 0), vec4(-1, -1, float(1.0 / 2147483647.0), float(-1.0 / 2147483647.0)),
            "int normalized: INT_MIN clamps to -1");
  va.setAttrib(1, VertexAttribPointer{bytesOf(u), 4, AttribType::UnsignedInt, true});
  expectVec(fetch(va, 0, 1), vec4(0, 1, float(2147483648.0 / 4294967295.0), float(3.0 / 4294967295.0)), "uint normalized");
  va.setAttrib(1, VertexAttribPointer{bytesOf(u), 4, AttribType::UnsignedInt, false});
  expectVec(fetch(va, 0, 1), vec4(0, 4294967296.0f, 2147483648.0f, 3), "uint");
  va.setAttrib(2, VertexAttribPointer{bytesOf(fx), 4, AttribType::Fixed, false});
  expectVec(fetch(va, 0, 2), vec4(1, -0.5f, 1.5f, 1.0f / 65536.0f), "GL_FIXED 16.16");
  va.setAttrib(2, VertexAttribPointer{bytesOf(fx), 4, AttribType::Fixed, true});  // normalized is ignored for fixed
  expectVec(fetch(va, 0, 2), vec4(1, -0.5f, 1.5f, 1.0f / 65536.0f), "GL_FIXED normalized flag");
}

TEST(VertexArray, HalfFloat) {
  const std::vector<uint16_t> h = {0x3C00, 0xC000, 0x7BFF, 0x0001,   // 1, -2, 65504 (max), 2^-24 (smallest subnormal)
                                   0x8000, 0x7C00, 0xFC00, 0x3555,   // -0, inf, -inf, 0.333251953125
                                   0x0400, 0x03FF, 0x83FF, 0x7E00};  // 2^-14, largest subnormal, its negative, NaN
  VertexArray va;
  va.setAttrib(0, VertexAttribPointer{bytesOf(h), 4, AttribType::HalfFloat, false});
  const float inf = std::numeric_limits<float>::infinity();
  expectVec(fetch(va, 0, 0), vec4(1, -2, 65504, std::ldexp(1.0f, -24)), "half 0");
  expectVec(fetch(va, 1, 0), vec4(-0.0f, inf, -inf, 0.333251953125f), "half 1");
  expectVec(fetch(va, 2, 0), vec4(std::ldexp(1.0f, -14), 1023 * std::ldexp(1.0f, -24), -1023 * std::ldexp(1.0f, -24), NAN),
            "half 2");
}

TEST(VertexArray, FloatAndDouble) {
  const std::vector<double> d = {0.1, -2.5, 1e-50, 3e38};
  VertexArray va;
  va.setAttrib(0, VertexAttribPointer{bytesOf(d), 4, AttribType::Double, false});
  expectVec(fetch(va, 0, 0), vec4(float(0.1), -2.5f, 0.0f, 3e38f), "double");
  const std::vector<float> f = {1.5f, -0.0f, 7.25f};
  va.setAttrib(1, VertexAttribPointer{bytesOf(f), 3, AttribType::Float, false});
  expectVec(fetch(va, 0, 1), vec4(1.5f, -0.0f, 7.25f, 1.0f), "float, size 3");
}

TEST(VertexArray, MissingComponentsReadAsZeroZeroZeroOne) {
  const std::vector<float> f = {1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12};
  for (int size = 1; size <= 4; ++size) {
    VertexArray va;
    va.setAttrib(4, VertexAttribPointer{bytesOf(f), size, AttribType::Float, false});
    const vec4 want[4] = {vec4(2, 0, 0, 1), vec4(3, 4, 0, 1), vec4(4, 5, 6, 1), vec4(5, 6, 7, 8)};  // vertex 1
    expectVec(fetch(va, 1, 4), want[size - 1], "size " + std::to_string(size));
  }
  // Integer types too.
  const std::vector<uint8_t> b = {10, 20, 30};
  VertexArray va;
  va.setAttrib(0, VertexAttribPointer{bytesOf(b), 1, AttribType::UnsignedByte, false});
  expectVec(fetch(va, 2, 0), vec4(30, 0, 0, 1), "ubyte size 1");
  va.setAttrib(0, VertexAttribPointer{bytesOf(b), 2, AttribType::UnsignedByte, true});
  expectVec(fetch(va, 0, 0), vec4(10.0f / 255.0f, 20.0f / 255.0f, 0, 1), "ubyte size 2 normalized");
}

TEST(VertexArray, StrideAndOffsetOfInterleavedData) {
  struct Vtx {
    float pos[3];
    uint8_t rgba[4];
    int16_t st[2];
  };
  static_assert(sizeof(Vtx) == 20);
  std::vector<Vtx> vs;
  for (int i = 0; i < 5; ++i)
    vs.push_back({{float(i), float(2 * i), -float(i)}, {uint8_t(50 * i), 255, 0, uint8_t(i)}, {int16_t(-i), int16_t(100 * i)}});
  VertexArray va;
  const auto bytes = bytesOf(vs);
  va.setAttrib(0, VertexAttribPointer{bytes, 3, AttribType::Float, false, sizeof(Vtx), offsetof(Vtx, pos)});
  va.setAttrib(1, VertexAttribPointer{bytes, 4, AttribType::UnsignedByte, true, sizeof(Vtx), offsetof(Vtx, rgba)});
  va.setAttrib(2, VertexAttribPointer{bytes, 2, AttribType::Short, false, sizeof(Vtx), offsetof(Vtx, st)});
  EXPECT_EQ(va.vertexCount(), 5u);
  for (uint32_t i = 0; i < 5; ++i) {
    expectVec(fetch(va, i, 0), vec4(float(i), float(2 * i), -float(i), 1), "pos " + std::to_string(i));
    expectVec(fetch(va, i, 1), vec4(float(50 * i) / 255.0f, 1, 0, float(i) / 255.0f), "rgba " + std::to_string(i));
    expectVec(fetch(va, i, 2), vec4(float(-int(i)), float(100 * i), 0, 1), "st " + std::to_string(i));
  }
  // The template form, with an offset into a float array: vertex 0 starts at float 1.
  const std::vector<float> f = {99, 1, 2, 3, 4, 5, 6};
  VertexArray vb;
  vb.setAttrib<float>(0, f, 2, AttribType::Float, false, 3 * sizeof(float), sizeof(float));
  EXPECT_EQ(vb.vertexCount(), 2u);
  expectVec(fetch(vb, 1, 0), vec4(4, 5, 0, 1), "stride 12, offset 4, vertex 1");
}

TEST(VertexArray, VertexCountIsWhatEveryEnabledBufferHoldsCompletely) {
  const std::vector<float> f(10, 0.0f);  // 40 bytes
  VertexArray va;
  EXPECT_EQ(va.vertexCount(), std::numeric_limits<size_t>::max()) << "no array enabled";
  va.setAttrib(0, VertexAttribPointer{bytesOf(f), 3, AttribType::Float, false});
  EXPECT_EQ(va.vertexCount(), 3u);  // 36 of 40 bytes
  va.setAttrib(0, VertexAttribPointer{bytesOf(f), 3, AttribType::Float, false, 0, 4});
  EXPECT_EQ(va.vertexCount(), 3u);  // bytes 4..40
  va.setAttrib(0, VertexAttribPointer{bytesOf(f), 3, AttribType::Float, false, 0, 8});
  EXPECT_EQ(va.vertexCount(), 2u);
  va.setAttrib(0, VertexAttribPointer{bytesOf(f), 3, AttribType::Float, false, 16, 0});
  EXPECT_EQ(va.vertexCount(), 2u);  // stride 16: elements at 0..12 and 16..28; 32..44 does not fit
  va.setAttrib(0, VertexAttribPointer{bytesOf(f), 4, AttribType::Double, false, 0, 16});
  EXPECT_EQ(va.vertexCount(), 0u);  // 24 bytes left, an element needs 32
  va.setAttrib(0, VertexAttribPointer{bytesOf(f), 1, AttribType::Float, false});
  const std::vector<uint8_t> b(7);
  va.setAttrib(1, VertexAttribPointer{bytesOf(b), 2, AttribType::UnsignedByte, false});
  EXPECT_EQ(va.vertexCount(), 3u) << "the smallest over the enabled arrays";
  va.disableAttrib(1);
  EXPECT_EQ(va.vertexCount(), 10u) << "a disabled array does not count";
}

TEST(VertexArray, DisabledAttributeReadsItsCurrentValue) {
  const std::vector<float> f = {1, 2, 3, 4};
  VertexArray va;
  expectVec(fetch(va, 0, 5), vec4(0, 0, 0, 1), "never set: the initial current value");
  va.setCurrentValue(5, vec4(9, 8, 7, 6));
  expectVec(fetch(va, 3, 5), vec4(9, 8, 7, 6), "glVertexAttrib4f");
  va.setAttrib(6, VertexAttribPointer{bytesOf(f), 4, AttribType::Float, false});
  expectVec(fetch(va, 0, 6), vec4(1, 2, 3, 4), "enabled");
  va.disableAttrib(6);
  expectVec(fetch(va, 0, 6), vec4(0, 0, 0, 1), "disabled again");
  va.setCurrentValue(6, vec4(-1, -2, -3, -4));
  expectVec(fetch(va, 0, 6), vec4(-1, -2, -3, -4), "disabled, current value set");
  VertexAttribPointer p{bytesOf(f), 4, AttribType::Float, false};
  p.enabled = false;
  va.setAttrib(7, p);
  expectVec(fetch(va, 0, 7), vec4(0, 0, 0, 1), "pointer set with enabled = false");
}

TEST(VertexArray, BadIndicesAndSizesThrow) {
  const std::vector<float> f = {1, 2, 3, 4};
  VertexArray va;
  EXPECT_THROW(va.setAttrib(16, VertexAttribPointer{bytesOf(f), 4}), Error);
  EXPECT_THROW(va.setAttrib(-1, VertexAttribPointer{bytesOf(f), 4}), Error);
  EXPECT_THROW(va.setAttrib(0, VertexAttribPointer{bytesOf(f), 0}), Error);
  EXPECT_THROW(va.setAttrib(0, VertexAttribPointer{bytesOf(f), 5}), Error);
  EXPECT_THROW(va.setAttrib(0, VertexAttribPointer{bytesOf(f), 4, AttribType(99)}), Error);
  EXPECT_THROW(va.disableAttrib(16), Error);
  EXPECT_THROW(va.setCurrentValue(-1, vec4(0)), Error);
  EXPECT_THROW(va.setCurrentValue(16, vec4(0)), Error);
  EXPECT_NO_THROW(va.setAttrib(15, VertexAttribPointer{bytesOf(f), 4}));
  EXPECT_EQ(va.vertexCount(), 1u);
}

// ---------------------------------------------------------------------------------------
// Through draw(): what the vertex shader receives, and the draw call's validation.
struct FetchProbe {
  struct Uniforms {
    std::vector<std::array<vec4, 3>>* seen = nullptr;  // by gl_VertexID
    std::atomic<int>* calls = nullptr;
    std::atomic<int>* fragments = nullptr;
  };
  struct Varyings {
    vec4 color;
  };
  static Varyings vertex(const Uniforms& u, const VertexIn& in, VertexOut& gl) {
    if (u.calls) u.calls->fetch_add(1);
    if (u.seen && in.vertexID < u.seen->size()) (*u.seen)[in.vertexID] = {in[0], in[1], in[2]};
    gl.position = in[0];
    return {in[1]};
  }
  static vec4 fragment(const Uniforms& u, Fragment<Varyings>& f) {
    if (u.fragments) u.fragments->fetch_add(1);
    return f.in().color;
  }
};

TEST(VertexArrayDraw, ShaderSeesConvertedAttributesAndVertexIds) {
  // Positions as normalized shorts, colours as normalized unsigned bytes, attribute 2 disabled.
  const std::vector<int16_t> pos = {-32767, -32767, 32767, -32767, 32767, 32767, -32767, 32767};
  const std::vector<uint8_t> col = {255, 128, 0, 255, 255, 128, 0, 255, 255, 128, 0, 255, 255, 128, 0, 255};
  VertexArray va;
  va.setAttrib(0, VertexAttribPointer{bytesOf(pos), 2, AttribType::Short, true});
  va.setAttrib(1, VertexAttribPointer{bytesOf(col), 4, AttribType::UnsignedByte, true});
  va.setCurrentValue(2, vec4(0.5f, 0.25f, 0.125f, 2.0f));
  std::vector<std::array<vec4, 3>> seen(4);
  std::atomic<int> calls{0};
  FetchProbe::Uniforms u{&seen, &calls, nullptr};
  Context ctx(2);
  Framebuffer fb(16, 16);
  fb.clearColor(vec4(0));
  const std::vector<uint32_t> idx = {0, 1, 2, 0, 2, 3};
  draw<FetchProbe>(ctx, fb, DrawState{}, va, u, DrawCall::elements(idx));
  EXPECT_GE(calls.load(), 4);
  const vec2 corner[4] = {vec2(-1, -1), vec2(1, -1), vec2(1, 1), vec2(-1, 1)};
  for (int i = 0; i < 4; ++i) {
    expectVec(seen[size_t(i)][0], vec4(corner[i], 0, 1), "position " + std::to_string(i));
    expectVec(seen[size_t(i)][1], vec4(1, 128.0f / 255.0f, 0, 1), "colour " + std::to_string(i));
    expectVec(seen[size_t(i)][2], vec4(0.5f, 0.25f, 0.125f, 2.0f), "current value " + std::to_string(i));
  }
  for (int y = 0; y < 16; ++y)
    for (int x = 0; x < 16; ++x) ASSERT_EQ(rgba(fb, x, y), (std::array<int, 4>{255, 128, 0, 255}));
}

TEST(VertexArrayDraw, FirstSkipsVerticesAndIncompleteTrianglesAreIgnored) {
  const std::vector<vec4> pos = {vec4(5, 5, 0, 1), vec4(5, 5, 0, 1), vec4(5, 5, 0, 1),  // off screen
                                 vec4(-1, -1, 0, 1), vec4(3, -1, 0, 1), vec4(-1, 3, 0, 1),
                                 vec4(-1, -1, 0, 1), vec4(1, -1, 0, 1)};  // 2 leftover vertices
  const std::vector<vec4> col(pos.size(), vec4(0, 1, 0, 1));
  VertexArray va;
  va.setAttrib<vec4>(0, pos, 4);
  va.setAttrib<vec4>(1, col, 4);
  std::vector<std::array<vec4, 3>> seen(8);
  std::atomic<int> fragments{0};
  FetchProbe::Uniforms u{&seen, nullptr, &fragments};
  Context ctx(2);
  Framebuffer fb(16, 16);
  draw<FetchProbe>(ctx, fb, DrawState{}, va, u, DrawCall::arrays(3, 5));
  EXPECT_EQ(fragments.load(), 256) << "one full-screen triangle, the 2 leftovers draw nothing";
  EXPECT_EQ(seen[3][0], pos[3]) << "gl_VertexID = first + i";
}

TEST(VertexArrayDraw, OutOfRangeIndicesThrowBeforeAnyWork) {
  const std::vector<vec4> pos = {vec4(-1, -1, 0, 1), vec4(3, -1, 0, 1), vec4(-1, 3, 0, 1)};
  VertexArray va;
  va.setAttrib<vec4>(0, pos, 4);
  std::atomic<int> calls{0}, fragments{0};
  FetchProbe::Uniforms u{nullptr, &calls, &fragments};
  Context ctx(2);
  Framebuffer fb(16, 16);
  fb.clearColor(vec4(0.5f));
  const uint32_t before = fb.color(3, 3);
  const std::vector<uint32_t> bad = {0, 1, 2, 0, 1, 3};
  EXPECT_THROW(draw<FetchProbe>(ctx, fb, DrawState{}, va, u, DrawCall::elements(bad)), Error);
  const std::vector<uint32_t> huge = {0, 1, 4294967295u};
  EXPECT_THROW(draw<FetchProbe>(ctx, fb, DrawState{}, va, u, DrawCall::elements(huge)), Error);
  EXPECT_THROW(draw<FetchProbe>(ctx, fb, DrawState{}, va, u, DrawCall::arrays(1, 3)), Error);
  EXPECT_THROW(draw<FetchProbe>(ctx, fb, DrawState{}, va, u, DrawCall::arrays(4, 3)), Error);
  EXPECT_THROW(draw<FetchProbe>(ctx, fb, DrawState{}, va, u, DrawCall::arrays(std::numeric_limits<size_t>::max(), 2)), Error)
      << "first + count wraps around";
  const std::vector<uint32_t> three = {0, 1, 2};
  EXPECT_THROW(draw<FetchProbe>(ctx, fb, DrawState{}, va, u, DrawCall{0, 6, three}), Error) << "count > indices";
  EXPECT_EQ(calls.load(), 0) << "no vertex was shaded";
  EXPECT_EQ(fragments.load(), 0);
  EXPECT_EQ(fb.color(3, 3), before);
  // The valid draw after all that works.
  EXPECT_NO_THROW(draw<FetchProbe>(ctx, fb, DrawState{}, va, u, DrawCall::elements(three)));
  EXPECT_EQ(fragments.load(), 256);
}

TEST(VertexArrayDraw, CountZeroDrawsNothing) {
  const std::vector<vec4> pos = {vec4(-1, -1, 0, 1), vec4(3, -1, 0, 1), vec4(-1, 3, 0, 1)};
  VertexArray va;
  va.setAttrib<vec4>(0, pos, 4);
  std::atomic<int> calls{0}, fragments{0};
  FetchProbe::Uniforms u{nullptr, &calls, &fragments};
  Context ctx(2);
  Framebuffer fb(16, 16);
  for (Primitive prim : {Primitive::Triangles, Primitive::Points, Primitive::Lines}) {
    DrawState st;
    st.primitive = prim;
    EXPECT_NO_THROW(draw<FetchProbe>(ctx, fb, st, va, u, DrawCall::arrays(0, 0)));
    EXPECT_NO_THROW(draw<FetchProbe>(ctx, fb, st, va, u, DrawCall::arrays(100, 0))) << "count 0: first is not checked";
    EXPECT_NO_THROW(draw<FetchProbe>(ctx, fb, st, va, u, DrawCall::elements({})));
  }
  EXPECT_EQ(calls.load(), 0);
  EXPECT_EQ(fragments.load(), 0);
}

TEST(VertexArrayDraw, NoEnabledArraysOnlyVertexIdVaries) {
  // A full-screen triangle generated from gl_VertexID alone.
  struct FromId {
    struct Uniforms {
      std::atomic<int>* fragments;
    };
    struct Varyings {
      float id;
    };
    static Varyings vertex(const Uniforms&, const VertexIn& in, VertexOut& gl) {
      const float x = in.vertexID == 1 ? 3.0f : -1.0f, y = in.vertexID == 2 ? 3.0f : -1.0f;
      gl.position = vec4(x, y, 0, 1) + in[0] - vec4(0, 0, 0, 1);  // in[0] is the current value (0,0,0,1)
      return {float(in.vertexID)};
    }
    static vec4 fragment(const Uniforms& u, Fragment<Varyings>&) {
      u.fragments->fetch_add(1);
      return vec4(1);
    }
  };
  VertexArray va;
  std::atomic<int> fragments{0};
  Context ctx(1);
  Framebuffer fb(8, 8);
  draw<FromId>(ctx, fb, DrawState{}, va, FromId::Uniforms{&fragments}, DrawCall::arrays(0, 3));
  EXPECT_EQ(fragments.load(), 64);
}

TEST(VertexArrayFetch, FetchEnabledRereadsOnlyTheEnabledAttributes) {
  // What draw() does within a chunk: fetch() the first vertex, fetchEnabled() the rest. Every
  // vertex must read as a fresh fetch() reads it, of every size, with a disabled attribute's
  // current value and a normalized byte attribute beside the floats.
  const std::vector<float> pos = {1, 2, 3, 4, 5, 6, 7, 8, 9};        // size 3
  const std::vector<float> uv = {0.5f, 0.25f, -1, 0.75f, 1.5f, -1, 2, 3, -1};  // size 2, stride 12
  const std::vector<float> single = {10, 20, 30};                     // size 1
  const std::vector<uint8_t> color = {255, 0, 51, 102, 0, 255, 204, 153, 17, 34, 68, 136};
  VertexArray va;
  va.setAttrib<float>(0, pos, 3);
  va.setAttrib<float>(1, uv, 2, AttribType::Float, false, 12, 0);
  va.setAttrib<float>(3, single, 1);
  va.setAttrib<uint8_t>(5, color, 4, AttribType::UnsignedByte, true);
  va.setCurrentValue(2, vec4(0.1f, 0.2f, 0.3f, 0.4f));  // attribute 2 is disabled
  VertexIn chunk;
  for (uint32_t v = 0; v < 3; ++v) {
    if (v == 0)
      va.fetch(v, chunk);
    else
      va.fetchEnabled(v, chunk);
    VertexIn fresh;
    va.fetch(v, fresh);
    EXPECT_EQ(chunk.vertexID, v);
    for (int i = 0; i < VertexIn::kMaxAttribs; ++i)
      EXPECT_EQ(chunk[i], fresh[i]) << "vertex " << v << ", attribute " << i;
  }
  EXPECT_EQ(chunk[0], vec4(7, 8, 9, 1));
  EXPECT_EQ(chunk[1], vec4(2, 3, 0, 1));
  EXPECT_EQ(chunk[2], vec4(0.1f, 0.2f, 0.3f, 0.4f));
  EXPECT_EQ(chunk[3], vec4(30, 0, 0, 1));
  EXPECT_EQ(chunk[5], vec4(17, 34, 68, 136) / 255.0f);
}

}  // namespace
}  // namespace rt
