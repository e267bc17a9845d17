#include "scene_io.h"
#include "test_support.h"
TEST_CASE("scene_io placeholder") { CHECK(!rlab::load_scene_file("/nonexistent.obj").ok()); }
