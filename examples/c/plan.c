/*
 * Plans the default scenario (multi-obstacle-3d, embedded in
 * default_scenario.h) through the dqrrt C API and prints the path.
 *
 *   plan [--iterations N] [--seed N] [--steering screw|decoupled] [--bits]
 *
 * --bits prints each path pose as the hexadecimal bit patterns of its seven
 * doubles (for an exact comparison with the Rust API; see .ci/capi.sh).
 * Exit status: 0 when a path was found, 1 when none was, 2 on an API error
 * or a bad argument.
 *
 * No heap: the planner lives in a static block, sized at run time by
 * dqrrt_planner_size() and checked against the block.
 */
#include <inttypes.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "dqrrt.h"
#include "default_scenario.h"

/* Room for the scenario's 4096 nodes (80 bytes each) and its zones. */
#define BLOCK_BYTES (400u * 1024u)
#define PATH_CAPACITY 512u

static uint64_t block[BLOCK_BYTES / sizeof(uint64_t)];
static dqrrt_pose path[PATH_CAPACITY];

/* Prints the failing call and its status; returns the exit code 2. */
static int fail(const char *call, dqrrt_status s) {
    fprintf(stderr, "plan: %s failed: %s (%d)\n", call, dqrrt_status_name(s), (int)s);
    return 2;
}

static int parse_u64(const char *text, uint64_t *out) {
    char *end = NULL;
    unsigned long long v;
    if (text == NULL || *text == '\0' || *text == '-') {
        return 0;
    }
    v = strtoull(text, &end, 10);
    if (*end != '\0') {
        return 0;
    }
    *out = (uint64_t)v;
    return 1;
}

static void print_bits(const dqrrt_pose *p) {
    double v[7];
    int i;
    memcpy(v, p->position, sizeof p->position);
    memcpy(v + 3, p->orientation, sizeof p->orientation);
    for (i = 0; i < 7; i++) {
        uint64_t b;
        memcpy(&b, &v[i], sizeof b);
        printf("%s%016" PRIx64, i == 0 ? "" : " ", b);
    }
    printf("\n");
}

int main(int argc, char **argv) {
    uint64_t iterations = SCENARIO_MAX_ITERATIONS;
    uint64_t seed = SCENARIO_SEED;
    uint32_t steering = DQRRT_STEERING_SCREW;
    int bits = 0;
    int i;
    dqrrt_config cfg;
    dqrrt_config_field field = DQRRT_CONFIG_FIELD_NONE;
    dqrrt_planner *planner = NULL;
    dqrrt_progress progress;
    dqrrt_status s;
    size_t need = 0;
    size_t n = 0;
    size_t dense = 0;

    for (i = 1; i < argc; i++) {
        if (strcmp(argv[i], "--iterations") == 0 && i + 1 < argc) {
            if (!parse_u64(argv[++i], &iterations) || iterations > UINT32_MAX) {
                fprintf(stderr, "plan: bad --iterations\n");
                return 2;
            }
        } else if (strcmp(argv[i], "--seed") == 0 && i + 1 < argc) {
            if (!parse_u64(argv[++i], &seed)) {
                fprintf(stderr, "plan: bad --seed\n");
                return 2;
            }
        } else if (strcmp(argv[i], "--steering") == 0 && i + 1 < argc) {
            i++;
            if (strcmp(argv[i], "screw") == 0) {
                steering = DQRRT_STEERING_SCREW;
            } else if (strcmp(argv[i], "decoupled") == 0) {
                steering = DQRRT_STEERING_DECOUPLED;
            } else {
                fprintf(stderr, "plan: bad --steering (screw|decoupled)\n");
                return 2;
            }
        } else if (strcmp(argv[i], "--bits") == 0) {
            bits = 1;
        } else {
            fprintf(stderr, "usage: plan [--iterations N] [--seed N] [--steering screw|decoupled] [--bits]\n");
            return 2;
        }
    }

    /* The scenario's settings on top of the library defaults. */
    s = dqrrt_config_default(&cfg);
    if (s != DQRRT_STATUS_OK) {
        return fail("dqrrt_config_default", s);
    }
    cfg.bounds = SCENARIO_BOUNDS;
    cfg.max_step = SCENARIO_MAX_STEP;
    cfg.goal_bias = SCENARIO_GOAL_BIAS;
    cfg.w_t = SCENARIO_W_T;
    cfg.w_r = SCENARIO_W_R;
    cfg.edge_resolution = SCENARIO_EDGE_RESOLUTION;
    cfg.rewire = DQRRT_REWIRE_FIXED;
    cfg.rewire_radius = SCENARIO_REWIRE_RADIUS;
    cfg.max_neighbours = DQRRT_MAX_NEIGHBOURS;
    cfg.max_nodes = SCENARIO_MAX_NODES;
    cfg.max_keep_out = SCENARIO_KEEP_OUT_COUNT;
    cfg.steering = steering;
    cfg.seed = seed;

    need = dqrrt_planner_size(cfg.max_nodes, cfg.max_keep_out);
    if (need == 0 || need > sizeof block) {
        fprintf(stderr, "plan: the planner needs %lu bytes, the block has %lu\n", (unsigned long)need,
                (unsigned long)sizeof block);
        return 2;
    }

    s = dqrrt_planner_init(block, sizeof block, &cfg, &planner);
    if (s == DQRRT_STATUS_INVALID_CONFIG) {
        (void)dqrrt_config_check(&cfg, &field);
        fprintf(stderr, "plan: invalid config field %s\n", dqrrt_config_field_name(field));
        return 2;
    }
    if (s != DQRRT_STATUS_OK) {
        return fail("dqrrt_planner_init", s);
    }
    s = dqrrt_planner_add_keep_out(planner, SCENARIO_KEEP_OUT, SCENARIO_KEEP_OUT_COUNT);
    if (s != DQRRT_STATUS_OK) {
        return fail("dqrrt_planner_add_keep_out", s);
    }
    s = dqrrt_planner_set_start_goal(planner, &SCENARIO_START, &SCENARIO_GOAL, &SCENARIO_TOLERANCE);
    if (s != DQRRT_STATUS_OK) {
        (void)dqrrt_planner_last_error_field(planner, &field);
        fprintf(stderr, "plan: field %s\n", dqrrt_config_field_name(field));
        return fail("dqrrt_planner_set_start_goal", s);
    }
    s = dqrrt_planner_run(planner, (uint32_t)iterations, &progress);
    if (s != DQRRT_STATUS_OK) {
        return fail("dqrrt_planner_run", s);
    }

    /* Ask for the length first (buf NULL, len 0), then copy. */
    s = dqrrt_planner_path(planner, NULL, 0, &n);
    if (s == DQRRT_STATUS_BUFFER_TOO_SMALL && n <= PATH_CAPACITY) {
        s = dqrrt_planner_path(planner, path, PATH_CAPACITY, &n);
    }
    if (!bits) {
        printf("dqrrt %s (C API, double), scenario %s\n", dqrrt_version_string(), SCENARIO_NAME);
        printf("steering   %s\n", steering == DQRRT_STEERING_SCREW ? "screw" : "decoupled");
        printf("seed       %" PRIu64 "\n", seed);
        printf("memory     %lu bytes (align %lu) for %u nodes, %u zones\n", (unsigned long)need,
               (unsigned long)dqrrt_planner_align(), (unsigned)cfg.max_nodes, (unsigned)cfg.max_keep_out);
        printf("solved     %s\n", progress.solved ? "true" : "false");
        printf("iterations %u\n", (unsigned)progress.iterations);
        printf("nodes      %u / %u\n", (unsigned)progress.nodes, (unsigned)cfg.max_nodes);
    }
    if (s == DQRRT_STATUS_NO_SOLUTION) {
        if (!bits) {
            printf("cost       -\npath       none\n");
        }
        return 1;
    }
    if (s != DQRRT_STATUS_OK) {
        return fail("dqrrt_planner_path", s);
    }
    if (bits) {
        for (i = 0; (size_t)i < n; i++) {
            print_bits(&path[i]);
        }
        return 0;
    }
    printf("cost       %.6f\n", progress.best_cost);
    printf("first sol. iteration %u\n", (unsigned)progress.first_solution_iteration);
    s = dqrrt_planner_dense_path(planner, 1.0, NULL, 0, &dense);
    if (s != DQRRT_STATUS_BUFFER_TOO_SMALL) {
        return fail("dqrrt_planner_dense_path", s);
    }
    printf("dense path %lu poses at 1 m spacing\n", (unsigned long)dense);
    printf("path       %lu poses (x y z m; w x y z)\n", (unsigned long)n);
    for (i = 0; (size_t)i < n; i++) {
        const dqrrt_pose *p = &path[i];
        printf("%4d  %9.4f %9.4f %9.4f   %8.5f %8.5f %8.5f %8.5f\n", i, p->position[0], p->position[1],
               p->position[2], p->orientation[0], p->orientation[1], p->orientation[2], p->orientation[3]);
    }
    s = dqrrt_planner_deinit(planner);
    if (s != DQRRT_STATUS_OK) {
        return fail("dqrrt_planner_deinit", s);
    }
    return 0;
}
