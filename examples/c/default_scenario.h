/* Generated from scenarios/multi-obstacle-3d.json by ffi/tests/c_scenario.rs; do not edit.
 * Regenerate: DQRRT_BLESS=1 cargo test -p dqrrt-ffi --test c_scenario */
#ifndef DQRRT_DEFAULT_SCENARIO_H
#define DQRRT_DEFAULT_SCENARIO_H

#include "dqrrt.h"

#define SCENARIO_NAME "multi-obstacle-3d"
#define SCENARIO_MAX_NODES 4096u
#define SCENARIO_MAX_ITERATIONS 4000u
#define SCENARIO_SEED 1u
#define SCENARIO_MAX_STEP 8.0
#define SCENARIO_GOAL_BIAS 0.05
#define SCENARIO_W_T 1.0
#define SCENARIO_W_R 10.0
#define SCENARIO_EDGE_RESOLUTION 0.5
#define SCENARIO_REWIRE_RADIUS 20.0
#define SCENARIO_KEEP_OUT_COUNT 30u

static const dqrrt_bounds SCENARIO_BOUNDS = {{0.0, 0.0, 0.0}, {100.0, 100.0, 100.0}};
static const dqrrt_pose SCENARIO_START = {{5.0, 5.0, 5.0}, {1.0, 0.0, 0.0, 0.0}};
static const dqrrt_pose SCENARIO_GOAL = {{95.0, 95.0, 95.0}, {0.7071068, 0.0, 0.0, 0.7071068}};
static const dqrrt_goal_tolerance SCENARIO_TOLERANCE = {1.0, 0.05};
static const dqrrt_sphere SCENARIO_KEEP_OUT[SCENARIO_KEEP_OUT_COUNT] = {
    {{13.4364, 84.7434, 76.3775}, 6.7855},
    {{49.5435, 44.9491, 65.1593}, 10.5211},
    {{9.386, 2.8347, 83.5765}, 8.0294},
    {{76.228, 0.2106, 44.5387}, 10.0508},
    {{22.8762, 94.5271, 90.1427}, 5.2141},
    {{2.5446, 54.1412, 93.9149}, 7.6684},
    {{21.6599, 42.2117, 2.9041}, 6.5518},
    {{43.7888, 49.5812, 23.3084}, 6.6161},
    {{21.8781, 45.9603, 28.9782}, 5.1504},
    {{83.7578, 55.6454, 64.2294}, 6.3013},
    {{99.2543, 85.9947, 12.089}, 7.3289},
    {{72.1484, 71.1192, 93.6441}, 7.9547},
    {{83.0036, 67.0306, 30.3369}, 9.1131},
    {{88.2479, 84.6197, 50.5284}, 9.123},
    {{3.4526, 24.274, 79.7404}, 7.9002},
    {{17.3007, 54.8799, 70.3041}, 9.7214},
    {{37.4703, 43.8962, 50.8426}, 10.4491},
    {{52.0938, 39.3255, 48.9694}, 5.207},
    {{4.3487, 70.3382, 98.3188}, 9.1523},
    {{39.36, 17.0349, 50.2239}, 11.8745},
    {{77.0523, 53.9617, 86.029}, 6.6252},
    {{51.3772, 95.2467, 57.7795}, 8.2139},
    {{26.9279, 54.7996, 95.7116}, 5.04},
    {{78.3655, 82.0486, 88.618}, 10.1835},
    {{80.914, 51.8678, 56.1358}, 7.9826},
    {{5.6123, 87.001, 56.9999}, 6.3989},
    {{50.472, 48.4925, 35.679}, 7.4225},
    {{53.8479, 62.3489, 61.2452}, 8.207},
    {{2.7975, 22.9605, 17.7211}, 9.0912},
    {{86.1009, 79.8439, 79.7098}, 10.7151},
};

#endif /* DQRRT_DEFAULT_SCENARIO_H */
