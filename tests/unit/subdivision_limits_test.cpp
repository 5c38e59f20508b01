// The triangle budget of subdivision (issue 17: a mesh within the old 50 M budget ran out of
// memory while refining) holds per mesh and for the scene as a whole, checked at validation
// before anything is refined (README "Limits").
#include "hostile_input.h"

using namespace glint;
namespace fs = std::filesystem;

TEST(SubdivisionLimits, SubdivisionBudgetHoldsForTheSceneAsAWhole) {
    // Seven cubes at level 8, 786,432 triangles each: every mesh is within the budget, the scene
    // (5,505,024) is not. Counted at validation: `glint check` refines nothing.
    const fs::path dir = test::hostile_dir("subdiv");
    std::string text = "glint: 1\nshapes:\n";
    for (int i = 0; i < 7; ++i)
        text += "  - {type: mesh, subdivision: {scheme: catmull-clark, level: 8}, vertices: "
                "[[-1,-1,-1],[1,-1,-1],[1,1,-1],[-1,1,-1],[-1,-1,1],[1,-1,1],[1,1,1],[-1,1,1]], "
                "faces: [[0,3,2,1],[4,5,6,7],[0,1,5,4],[2,3,7,6],[1,2,6,5],[0,4,7,3]]}\n";
    const fs::path file = dir / "cubes.yaml";
    test::write_text(file, text);
    const test::Cli r = test::run_glint("check '" + file.string() + "'");
    EXPECT_EQ(r.exit_code, 2) << r.stderr_text;
    EXPECT_EQ(r.stderr_text, file.string() + ":9:31: error: shapes[6] key \"subdivision\": the "
                                             "scene's subdivided meshes have 5505024 triangles "
                                             "in all up to this one (expected at most 5000000; a "
                                             "limit, see the README's \"Limits\")\n");
}
