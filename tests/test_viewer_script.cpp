// The viewer's event script and key table (src/viewer/event_script.h,
// key_bindings.h), without a window: what parses into which steps, and which
// lines are refused with the file and line named.
#include "error_matchers.h"

#include "viewer/event_script.h"
#include "viewer/key_bindings.h"

#include "phongrast/error.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <string>
#include <unistd.h>

using namespace phongrast;
using namespace phongrast::viewer;
using phongrast::testing::errorOf;
using phongrast::testing::mentions;
using Kind = ScriptStep::Kind;

TEST(ViewerScript, EveryStepParses)
{
    const std::vector<ScriptStep> steps = parseEventScript("# a comment line\n"
                                                           "orbit 120 -30\n"
                                                           "\n"
                                                           "  pan\t-5 7   # trailing comment\n"
                                                           "zoom -3\r\n"
                                                           "key p\n"
                                                           "key shift+Left\n"
                                                           "key Keypad +\n"
                                                           "resize 640 480\n"
                                                           "save frames/a frame.png\n"
                                                           "quit\n",
                                                           "s.txt");
    ASSERT_EQ(steps.size(), 9u);
    EXPECT_EQ(steps[0].kind, Kind::Orbit);
    EXPECT_EQ(steps[0].x, 120);
    EXPECT_EQ(steps[0].y, -30);
    EXPECT_EQ(steps[0].line, 2);
    EXPECT_EQ(steps[1].kind, Kind::Pan);
    EXPECT_EQ(steps[1].x, -5);
    EXPECT_EQ(steps[1].y, 7);
    EXPECT_EQ(steps[1].line, 4);
    EXPECT_EQ(steps[2].kind, Kind::Zoom);
    EXPECT_EQ(steps[2].y, -3);
    EXPECT_EQ(steps[3].kind, Kind::Key);
    EXPECT_EQ(steps[3].text, "p");
    EXPECT_FALSE(steps[3].shift);
    EXPECT_EQ(steps[4].text, "Left");
    EXPECT_TRUE(steps[4].shift);
    EXPECT_EQ(steps[5].text, "Keypad +");
    EXPECT_EQ(steps[6].kind, Kind::Resize);
    EXPECT_EQ(steps[6].x, 640);
    EXPECT_EQ(steps[6].y, 480);
    EXPECT_EQ(steps[7].kind, Kind::Save);
    EXPECT_EQ(steps[7].text, "frames/a frame.png");
    EXPECT_EQ(steps[8].kind, Kind::Quit);
    EXPECT_EQ(steps[8].line, 11);
    EXPECT_TRUE(parseEventScript("", "empty").empty());
    EXPECT_TRUE(parseEventScript("# nothing\n\n   \n", "comments").empty());
}

TEST(ViewerScript, BadLinesNameTheFileAndLine)
{
    using namespace std::string_literals;
    const std::pair<std::string, std::string> cases[] = {
        {"orbit 1 2\nspin 3\n", "s.txt:2: unknown step 'spin'"},
        {"orbit 1\n", "s.txt:1: 'orbit' takes the form 'orbit DX DY'"},
        {"pan 1 2 3\n", "s.txt:1: 'pan' takes the form 'pan DX DY'"},
        {"orbit 1.5 2\n", "s.txt:1: DX '1.5' is not a whole number from -100000 to 100000"},
        {"orbit 1 100001\n", "s.txt:1: DY '100001' is not a whole number"},
        {"orbit 1 99999999999999999999\n", "is not a whole number"},
        {"zoom\n", "s.txt:1: 'zoom' takes the form 'zoom N'"},
        {"zoom 1001\n", "N '1001' is not a whole number from -1000 to 1000"},
        {"resize 0 10\n", "W '0' is not a whole number from 1 to 16384"},
        {"resize 10 16385\n", "H '16385'"},
        {"key\n", "s.txt:1: 'key' takes the form 'key NAME'"},
        {"key z\n", "s.txt:1: the viewer binds no action to the key 'z'"},
        {"key shift+z\n", "the key 'z' with Shift"},
        {"save\n", "s.txt:1: 'save' takes the form 'save PATH'"},
        {"save   # only a comment\n", "'save' takes the form"},
        {"quit now\n", "s.txt:1: 'quit' takes the form 'quit'"},
        {"orbit 1 2\nor\0bit 1 2\n"s, "s.txt:2: a NUL byte"},
    };
    for (const auto& [text, message] : cases)
        EXPECT_TRUE(mentions(errorOf([&] { parseEventScript(text, "s.txt"); }), {message})) << text;
}

TEST(ViewerScript, SizeLimitsAndFilesAreEnforced)
{
    std::string many;
    for (std::size_t i = 0; i <= kMaxScriptSteps; ++i) many += "zoom 1\n";
    EXPECT_TRUE(mentions(errorOf([&] { parseEventScript(many, "many"); }), {"many:100001: more than 100000 steps"}));
    const std::string huge(kMaxScriptBytes + 1, '#');
    EXPECT_TRUE(mentions(errorOf([&] { parseEventScript(huge, "huge"); }), {"huge: the script has 4194305 bytes"}));

    const std::filesystem::path dir =
        std::filesystem::temp_directory_path() / ("phongrast-viewer-script-" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir);
    std::ofstream((dir / "ok.txt").string()) << "orbit 3 4\nsave x.png\n";
    const std::vector<ScriptStep> steps = readEventScript((dir / "ok.txt").string());
    ASSERT_EQ(steps.size(), 2u);
    EXPECT_EQ(steps[1].text, "x.png");
    EXPECT_TRUE(mentions(errorOf([&] { readEventScript((dir / "missing.txt").string()); }),
                         {"missing.txt: cannot open the script"}));
    EXPECT_TRUE(mentions(errorOf([&] { readEventScript(dir.string()); }), {"is a directory, not a script"}));
    std::filesystem::remove_all(dir);
}

TEST(ViewerKeys, TheTableIsConsistentAndLookupsFollowIt)
{
    std::set<std::pair<std::string, bool>> seen;
    for (const KeyBinding& b : keyBindings()) {
        EXPECT_TRUE(seen.insert({std::string(b.key), b.shift}).second) << "bound twice: " << b.key;
        EXPECT_EQ(actionForKey(b.key, b.shift), b.action) << b.key;
        EXPECT_FALSE(b.help.empty()) << b.key;
    }
    EXPECT_EQ(actionForKey("f", false), Action::ShadingFlat); // letters in either case
    EXPECT_EQ(actionForKey("F", true), Action::ShadingFlat);  // a binding without Shift takes it too
    EXPECT_EQ(actionForKey("Left", false), Action::OrbitLeft);
    EXPECT_EQ(actionForKey("left", true), Action::PanLeft);   // the Shift binding wins
    EXPECT_EQ(actionForKey("Keypad +", false), Action::ZoomIn);
    EXPECT_EQ(actionForKey("=", true), Action::ZoomIn);       // + on a US keyboard
    EXPECT_FALSE(actionForKey("Z", false));
    EXPECT_FALSE(actionForKey("", false));
    // Every action has a key.
    std::set<Action> bound;
    for (const KeyBinding& b : keyBindings()) bound.insert(b.action);
    EXPECT_EQ(bound.size(), std::size_t(Action::Quit) + 1);
}
