/*
 * A robot's real-time loop in C on the hylo C API, run open loop: the measured state handed to
 * each tick is the configuration and velocity the controller commanded in the previous one (as
 * the controller's open-loop tests and `hylo latency` do), so every tick is a real, warm tick.
 *
 * The run: 1 s standing (STOP), 2 s driving at (0.3, 0.1) m/s, then HYBRID_CROSSING at 0.15 m/s
 * towards a thin plane (5 cm x 40 cm, 10 cm high) placed 1 m ahead and 0.3 m to the left of the
 * base when the crossing starts.
 *
 *   open_loop URDF DESCRIPTION TICKS OUT
 *
 * writes one line per tick to OUT ("-": standard output): the tick number, the fault code, whether
 * the command is the safe one, the number of supporting legs, then every number of the joint command (positions, velocities,
 * efforts, wheel velocities) as the 16 hex digits of its IEEE 754 bits, so that a reader can
 * check them bit for bit (capi/tests/c_example.rs compares them with the Rust controller's).
 *
 * Build (from the repository, after `cargo build -p hylo-capi --release`):
 *   cc -std=c11 -O2 -ffp-contract=off -Icapi/include capi/examples/open_loop.c \
 *      target/release/libhylo_capi.a -lm -lpthread -ldl -o open_loop
 */
#include <inttypes.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "hylo.h"

/* Prints why a call was refused and exits. */
static void check(HyloError code, const HyloController *c, const char *what) {
    if (code != HYLO_ERROR_OK) {
        char message[512];
        hylo_controller_last_error(c, message, sizeof message);
        fprintf(stderr, "open_loop: %s: %s: %s\n", what, hylo_error_name((uint32_t)code), message);
        exit(1);
    }
}

static void print_bits(FILE *out, const double *x, size_t n) {
    for (size_t i = 0; i < n; i++) {
        uint64_t bits;
        memcpy(&bits, &x[i], sizeof bits);
        fprintf(out, " %016" PRIx64, bits);
    }
}

int main(int argc, char **argv) {
    if (argc != 5) {
        fprintf(stderr, "usage: open_loop URDF DESCRIPTION TICKS OUT\n");
        return 2;
    }
    long ticks = strtol(argv[3], NULL, 10);
    FILE *out = strcmp(argv[4], "-") == 0 ? stdout : fopen(argv[4], "w");
    if (out == NULL) {
        perror(argv[4]);
        return 1;
    }

    /* Set-up: the only allocation. */
    HyloController *c = NULL;
    char message[512];
    HyloError code = hylo_controller_new(argv[1], argv[2], NULL, &c, message, sizeof message);
    if (code != HYLO_ERROR_OK) {
        fprintf(stderr, "open_loop: %s: %s\n", hylo_error_name((uint32_t)code), message);
        return 1;
    }
    HyloDimensions dims;
    check(hylo_controller_dimensions(c, &dims), c, "dimensions");
    double *q = calloc(dims.nq, sizeof *q);
    double *v = calloc(dims.nv, sizeof *v);
    double *position = calloc(dims.n_joints, sizeof *position);
    double *velocity = calloc(dims.n_joints, sizeof *velocity);
    double *effort = calloc(dims.n_joints, sizeof *effort);
    double *wheel_velocity = calloc(dims.n_wheels, sizeof *wheel_velocity);
    if (!q || !v || !position || !velocity || !effort || !wheel_velocity) {
        fprintf(stderr, "open_loop: out of memory\n");
        return 1;
    }
    check(hylo_controller_standing_configuration(c, 0.0, q, dims.nq), c, "standing");

    HyloObstacle plane = {0};
    HyloTerrain terrain = {.ground_height = 0.0, .obstacles = &plane, .n_obstacles = 0};
    HyloJointCommand joint_command = {
        .position = position,
        .velocity = velocity,
        .effort = effort,
        .n_joints = dims.n_joints,
        .wheel_velocity = wheel_velocity,
        .n_wheels = dims.n_wheels,
    };
    HyloTickReport report;
    const double dt = 1.0 / dims.rate;
    double t = 0.0;

    /* The real-time loop: no allocation, no system call inside hylo_controller_tick. */
    for (long k = 0; k < ticks; k++) {
        HyloCommand command = {.mode = HYLO_MODE_STOP, .length_scale = 1.0, .width_scale = 1.0};
        if (t >= 3.0) {
            command.mode = HYLO_MODE_HYBRID_CROSSING;
            command.vx = 0.15;
            if (terrain.n_obstacles == 0) {
                plane = (HyloObstacle){
                    .position = {q[0] + 1.0, q[1] + 0.3, 0.05},
                    .orientation = {0.0, 0.0, 0.0, 1.0},
                    .size = {0.05, 0.4, 0.1},
                };
                terrain.n_obstacles = 1;
            }
        } else if (t >= 1.0) {
            command.mode = HYLO_MODE_DRIVE;
            command.vx = 0.3;
            command.vy = 0.1;
        }
        HyloMeasuredState state = {.time = t, .q = q, .nq = dims.nq, .v = v, .nv = dims.nv};
        check(hylo_controller_tick(c, &state, &command, &terrain, &joint_command, &report), c,
              "tick");
        if (report.fault != HYLO_FAULT_NONE) {
            char why[256];
            hylo_controller_fault_message(c, why, sizeof why);
            fprintf(stderr, "open_loop: tick %" PRIu64 " sent the safe command: %s\n", report.tick,
                    why);
        }
        fprintf(out, "%" PRIu64 " %" PRIu32 " %d %" PRIu32, report.tick, report.fault,
                joint_command.safe ? 1 : 0, report.n_support);
        print_bits(out, position, dims.n_joints);
        print_bits(out, velocity, dims.n_joints);
        print_bits(out, effort, dims.n_joints);
        print_bits(out, wheel_velocity, dims.n_wheels);
        fputc('\n', out);

        /* Open loop: the commanded robot is the next measured one. */
        check(hylo_controller_commanded_configuration(c, q, dims.nq), c, "configuration");
        check(hylo_controller_commanded_velocity(c, v, dims.nv), c, "velocity");
        t += dt;
    }

    hylo_controller_free(c);
    free(q);
    free(v);
    free(position);
    free(velocity);
    free(effort);
    free(wheel_velocity);
    if (out != stdout) {
        fclose(out);
    }
    return 0;
}
