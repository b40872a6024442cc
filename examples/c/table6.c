/* Table 6 of Ma et al. (2010) through the C API: endurance times [s] of the
 * shoulder and the elbow for the 2.5 kg and 3.5 kg tools, for workers at
 * -2, -1, 0, +1, +2 standard deviations of the population strength.
 *
 * Loads: inverse dynamics at the paper's posture (q1 = -30 deg, q4 = -90 deg),
 * thrust 24.525 N, tool 2.5 / 3.5 kg; strengths of the shoulder and elbow
 * flexion groups: Gmax = mean + z SD (Table 5); endurance: Eq. 2 under a
 * constant load, k = 1/min.
 *
 * Output, one line per row: "<mass> kg <joint>: t(-2) t(-1) t(0) t(+1) t(+2)". */
#include <stdio.h>
#include <stdlib.h>

#include "arm_fatigue.h"

#define PI 3.14159265358979323846

static void check(AfStatus status, const char *what)
{
    if (status != AF_OK) {
        fprintf(stderr, "%s failed (%d): %s\n", what, (int)status, af_last_error_message());
        exit(EXIT_FAILURE);
    }
}

int main(void)
{
    static const double masses[2] = {2.5, 3.5};
    const double q[5] = {-30.0 * PI / 180.0, 0.0, 0.0, -90.0 * PI / 180.0, 0.0};
    const double zero[5] = {0.0, 0.0, 0.0, 0.0, 0.0};
    AfArmParameters params;
    AfArm *arm = NULL;
    int m, joint, n;

    check(af_arm_parameters_default(&params), "af_arm_parameters_default");
    check(af_arm_new(&params, &arm), "af_arm_new");

    for (m = 0; m < 2; m++) {
        AfLoads loads = {0};
        const AfTorsoMotion still = {0}; /* the paper's torso: still and upright */
        double tau[5];
        loads.tool_mass = masses[m];
        loads.thrust = 24.525;
        check(af_arm_joint_torques(arm, q, zero, zero, &loads, &still, tau), "af_arm_joint_torques");

        for (joint = 0; joint < 2; joint++) {
            /* Flexion loads are -tau1 (shoulder) and -tau4 (elbow): the
             * flexion groups' moments in OpenSim's signs. */
            const int group = joint == 0 ? AF_GROUP_SHOULDER_FLEXION : AF_GROUP_ELBOW_FLEXION;
            const double load = joint == 0 ? -tau[0] : -tau[3];
            const double k = params.groups[group].fatigue_rate_per_min / 60.0;
            printf("%.1f kg %s:", masses[m], joint == 0 ? "shoulder" : "elbow");
            for (n = -2; n <= 2; n++) {
                AfStrengths gmax;
                double t;
                check(af_strength(arm, q[0], q[3], (double)n, (double)n, &gmax), "af_strength");
                check(af_endurance_time(load / (joint == 0 ? gmax.shoulder : gmax.elbow), k, &t),
                      "af_endurance_time");
                printf(" %.3f", t);
            }
            printf("\n");
        }
    }
    af_arm_free(arm);
    return EXIT_SUCCESS;
}
