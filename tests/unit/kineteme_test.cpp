#include "grammar/kineteme.hpp"

#include <gtest/gtest.h>

namespace hal {
namespace {

constexpr Kineteme all[] = {Kineteme::B, Kineteme::G, Kineteme::R, Kineteme::Y};

TEST(Kineteme, SignsFollowTheDefinition) {
    EXPECT_EQ(velocity_sign(Kineteme::B), +1);
    EXPECT_EQ(acceleration_sign(Kineteme::B), +1);
    EXPECT_EQ(velocity_sign(Kineteme::G), +1);
    EXPECT_EQ(acceleration_sign(Kineteme::G), -1);
    EXPECT_EQ(velocity_sign(Kineteme::R), -1);
    EXPECT_EQ(acceleration_sign(Kineteme::R), -1);
    EXPECT_EQ(velocity_sign(Kineteme::Y), -1);
    EXPECT_EQ(acceleration_sign(Kineteme::Y), +1);
}

TEST(Kineteme, LettersRoundTrip) {
    for (Kineteme k : all) EXPECT_EQ(kineteme_from_char(to_char(k)), k);
    for (char c : std::string_view("bgryXZ0 +")) EXPECT_FALSE(kineteme_from_char(c).has_value()) << c;
}

// Every ordered pair, written out: the six transitions of the paper and the
// reason each other pair is impossible.
TEST(Kineteme, AllSixteenOrderedPairs) {
    using K = Kineteme;
    using T = Transition;
    struct Case { K from, to; T expected; };
    const Case cases[] = {
        {K::B, K::B, T::repeated},             {K::B, K::G, T::allowed},
        {K::B, K::R, T::double_flip},          {K::B, K::Y, T::against_acceleration},
        {K::G, K::B, T::allowed},              {K::G, K::G, T::repeated},
        {K::G, K::R, T::allowed},              {K::G, K::Y, T::double_flip},
        {K::R, K::B, T::double_flip},          {K::R, K::G, T::against_acceleration},
        {K::R, K::R, T::repeated},             {K::R, K::Y, T::allowed},
        {K::Y, K::B, T::allowed},              {K::Y, K::G, T::double_flip},
        {K::Y, K::R, T::allowed},              {K::Y, K::Y, T::repeated},
    };
    for (const Case& c : cases)
        EXPECT_EQ(classify(c.from, c.to), c.expected) << to_char(c.from) << "->" << to_char(c.to);
}

// Each allowed transition changes exactly one sign, and a velocity sign
// change goes the way the acceleration points.
TEST(Kineteme, AllowedTransitionsChangeOneSignTheWayAccelerationPushes) {
    int allowed = 0;
    for (Kineteme a : all)
        for (Kineteme b : all) {
            if (classify(a, b) != Transition::allowed) continue;
            ++allowed;
            int flips = (velocity_sign(a) != velocity_sign(b)) + (acceleration_sign(a) != acceleration_sign(b));
            EXPECT_EQ(flips, 1);
            if (velocity_sign(a) != velocity_sign(b)) {
                EXPECT_EQ(velocity_sign(b), acceleration_sign(a));
            }
        }
    EXPECT_EQ(allowed, 6);
}

}  // namespace
}  // namespace hal
