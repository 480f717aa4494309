// figures/: the CVI graph and the atom bars put the right colours in the
// right places (rendered to PNG and read back).
#include <gtest/gtest.h>

#include <cmath>

#include "figures/atom_bars.hpp"
#include "figures/cvi_graph.hpp"
#include "tests/unit/plot_support.hpp"

namespace hal::figures {
namespace {

unsigned hex(const plot::Colour& c) {
    auto byte = [](double v) { return static_cast<unsigned>(std::lround(v * 255)); };
    return byte(c.r) << 16 | byte(c.g) << 8 | byte(c.b);
}

unsigned at_centre(const test::Image& image, const plot::Rect& r) {
    return image.pixel(static_cast<int>(r.x + r.width / 2), static_cast<int>(r.y + r.height / 2));
}

// 2 views × 4 frames: view 0 B G R Y, view 1 B B (none) Y.
measures::Cvi hand_made(measures::StateSystem system) {
    measures::Cvi c;
    c.system = system;
    c.views = 2;
    c.frames = 4;
    if (system == measures::StateSystem::four) c.states = {0, 1, 2, 3, 0, 0, measures::no_state, 3};
    else c.states = {0, 0, 1, 1, 0, 1, measures::no_state, 0};
    measures::measure_invariance(c);
    c.compactness = {4, 2};
    c.mean_compactness = 3;
    return c;
}

std::string render_png(const CviGraph& graph, const CviLayout& layout, double pixels_per_point = 1) {
    plot::Canvas canvas(layout.width, layout.height);
    draw_cvi_graph(canvas, graph, layout);
    std::string error;
    std::optional<std::string> png = canvas.render(plot::ImageFormat::png, error, pixels_per_point);
    EXPECT_TRUE(png) << error;
    return png.value_or("");
}

TEST(CviGraph, StateColoursAreDistinct) {
    using measures::StateSystem;
    std::vector<unsigned> four;
    for (std::int8_t s : {0, 1, 2, 3, -1}) four.push_back(hex(state_colour(StateSystem::four, s)));
    EXPECT_EQ(four, (std::vector<unsigned>{0x0072B2, 0x009E73, 0xD55E00, 0xF0E442, 0xC8C8C8}));
    EXPECT_EQ(hex(state_colour(StateSystem::two, 0)), 0x0072B2u);
    EXPECT_EQ(hex(state_colour(StateSystem::two, 1)), 0xD55E00u);
    EXPECT_EQ(hex(state_colour(StateSystem::two, measures::no_state)), 0xC8C8C8u);
}

TEST(CviGraph, CellsHaveTheirStatesColours) {
    for (measures::StateSystem system : {measures::StateSystem::four, measures::StateSystem::two}) {
        const measures::Cvi c = hand_made(system);
        // the measure of the hand-made states: frame 0 all agree, frame 2 one view
        EXPECT_EQ(c.invariance[0], 1);
        EXPECT_EQ(c.counted[2], 1u);
        CviGraph graph{&c, 10, {0, 180}, "tiny", "knee", "internal"};
        const CviLayout layout = cvi_layout(c, 10);
        // 4 frames at 10 Hz: 0.4 s across the matrix
        EXPECT_DOUBLE_EQ(layout.cell(0, 3).right(), layout.matrix.right());
        EXPECT_DOUBLE_EQ(layout.cell(1, 0).y, layout.matrix.y + layout.row);
        test::Image image(render_png(graph, layout));
        ASSERT_EQ(image.width(), static_cast<int>(std::ceil(layout.width)));
        for (std::size_t v = 0; v < 2; ++v)
            for (std::size_t k = 0; k < 4; ++k)
                EXPECT_EQ(at_centre(image, layout.cell(v, k)), hex(state_colour(system, c.state(v, k))))
                    << "view " << v << " frame " << k;
    }
}

TEST(CviGraph, InvarianceCurvePassesThroughEachFramesMeasure) {
    const measures::Cvi c = hand_made(measures::StateSystem::four);
    // four-state: frame 0 both B (1), frame 1 G and B (0.5), frame 2 one view (1), frame 3 both Y (1)
    EXPECT_EQ(c.invariance, (std::vector<double>{1, 0.5, 1, 1}));
    CviGraph graph{&c, 10, {0, 180}, "tiny", "knee", "internal"};
    const CviLayout layout = cvi_layout(c, 10);
    // 4 pixels per point: the 1 pt curve is 4 pixels wide, its middle pixel black
    test::Image image(render_png(graph, layout, 4));
    auto pixel = [&](double t, double measure) {
        return image.pixel(static_cast<int>(4 * layout.time(t)), static_cast<int>(4 * layout.measure(measure)));
    };
    // the curve's vertex at the centre of frame 1 (0.15 s), at 0.5, is black;
    // the panel is white at 0.75 there (the curve crosses 0.75 at 0.1 s and 0.2 s)
    EXPECT_EQ(pixel(0.15, 0.5), 0x000000u);
    EXPECT_EQ(pixel(0.15, 0.75), 0xffffffu);
    EXPECT_EQ(pixel(0.05, 1), 0x000000u);
}

checked::Track track(const char* joint, const char* channel, std::vector<checked::Atom> atoms) {
    checked::Track t;
    t.joint = joint;
    t.channel = channel;
    for (const checked::Atom& a : atoms) t.word.push_back(a.kineteme);
    t.atoms = std::move(atoms);
    return t;
}

TEST(AtomBars, BarsHaveKinetemeColoursLengthsAndThicknesses) {
    checked::Action action;
    action.name = "walk";
    action.tracks = {track("knee", "Xrotation", {{Kineteme::B, 10, 20}, {Kineteme::G, 5, 10}, {Kineteme::R, 15, -20}}),
                     track("hip", "Xrotation", {{Kineteme::Y, 20, 5}, {Kineteme::B, 10, 15}})};
    const AtomBarsLayout layout = atom_bars_layout(action, 10);
    EXPECT_EQ(layout.largest_rotation, 20);
    const checked::Atom& g = action.tracks[0].atoms[1];
    plot::Rect big = layout.bar(0, checked::ChannelKind::rotation, action.tracks[0].atoms[0], 0);
    plot::Rect half = layout.bar(0, checked::ChannelKind::rotation, g, 10);
    // thickness: 85% of a row for the largest |displacement|, half of it for half
    EXPECT_DOUBLE_EQ(big.height, 0.85 * layout.row);
    EXPECT_DOUBLE_EQ(half.height, 0.85 * layout.row / 2);
    // length: the duration, 1 s and 0.5 s at 10 Hz
    EXPECT_DOUBLE_EQ(big.width, layout.time(1) - layout.time(0));
    EXPECT_DOUBLE_EQ(half.x, big.right());
    EXPECT_DOUBLE_EQ(half.width, layout.time(1.5) - layout.time(1));

    plot::Canvas canvas(layout.width, layout.height);
    draw_atom_bars(canvas, action, "tiny", layout);
    std::string error;
    std::optional<std::string> png = canvas.render(plot::ImageFormat::png, error, 1);
    ASSERT_TRUE(png) << error;
    test::Image image(*png);
    using measures::StateSystem;
    EXPECT_EQ(at_centre(image, big), hex(state_colour(StateSystem::four, 0)));
    EXPECT_EQ(at_centre(image, half), hex(state_colour(StateSystem::four, 1)));
    const checked::Atom& r = action.tracks[0].atoms[2];
    EXPECT_EQ(at_centre(image, layout.bar(0, checked::ChannelKind::rotation, r, 15)), hex(state_colour(StateSystem::four, 2)));
    plot::Rect y = layout.bar(1, checked::ChannelKind::rotation, action.tracks[1].atoms[0], 0);
    EXPECT_EQ(at_centre(image, y), hex(state_colour(StateSystem::four, 3)));
    // above the half-thickness G bar, within the row: not the bar's colour
    EXPECT_NE(image.pixel(static_cast<int>(half.x + half.width / 2), static_cast<int>(half.y - 3)),
              hex(state_colour(StateSystem::four, 1)));
}

// After the last test of the process: free cairo's and fontconfig's caches,
// which LeakSanitizer would otherwise report (plot/canvas.hpp).
class ReleaseCairoCaches : public ::testing::Environment {
public:
    void TearDown() override { plot::release_caches(); }
};
[[maybe_unused]] const ::testing::Environment* const release_cairo_caches =
    ::testing::AddGlobalTestEnvironment(new ReleaseCairoCaches);

}  // namespace
}  // namespace hal::figures
