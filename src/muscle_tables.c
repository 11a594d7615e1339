/* muscle_tables.c - Anderson, Madigan & Nussbaum 2007 (J Biomech 40:3105),
 * Table 3 mean coefficients, young male and young female subjects, in the
 * order of ps_exertion (hip ext, hip flex, knee ext, knee flex, plantarflex,
 * dorsiflex). Columns C1..C6 (units in pedalsim/muscle.h).
 *
 * Young male: the transcription in RBDL's muscle addon (docs/model.md section 3).
 * Two public transcriptions disagree on knee-extension C3 (1.133 vs 1.135)
 * and on the sign of plantarflexion C3; 1.133 and +0.408 are used (+0.408
 * puts the plantarflexion optimum at 23 deg dorsiflexion, where the triceps
 * surae is long; -0.408 would put it at 23 deg plantarflexion).
 * Young female: docs/model.md section 3 (same table). */
#include "pedalsim/muscle.h"

const ps_anderson_coef ps_anderson_young_male[PS_N_EXERTION] = {
    {0.161, 0.958, 0.932, 1.578, 3.190, 0.242},  /* hip extension        */
    {0.113, 0.738, -0.214, 2.095, 4.267, 0.218}, /* hip flexion          */
    {0.163, 1.258, 1.133, 1.517, 3.952, 0.095},  /* knee extension       */
    {0.087, 0.869, 0.522, 2.008, 5.233, 0.304},  /* knee flexion         */
    {0.095, 1.391, 0.408, 0.987, 3.558, 0.295},  /* ankle plantarflexion */
    {0.033, 1.510, -0.187, 0.699, 1.940, 0.828}, /* ankle dorsiflexion   */
};

const ps_anderson_coef ps_anderson_young_female[PS_N_EXERTION] = {
    {0.181, 0.697, 1.242, 1.567, 3.164, 0.164},  /* hip extension        */
    {0.127, 0.650, -0.350, 2.136, 4.349, 0.156}, /* hip flexion          */
    {0.159, 1.187, 1.274, 1.393, 3.623, 0.173},  /* knee extension       */
    {0.080, 0.873, 0.635, 1.698, 4.412, 0.175},  /* knee flexion         */
    {0.104, 1.399, 0.424, 0.862, 3.109, 0.189},  /* ankle plantarflexion */
    {0.027, 1.079, -0.302, 0.864, 2.399, 0.771}, /* ankle dorsiflexion   */
};

const char *ps_exertion_name(int exertion)
{
    switch (exertion) {
    case PS_EX_HIP_EXT: return "hip extension";
    case PS_EX_HIP_FLEX: return "hip flexion";
    case PS_EX_KNEE_EXT: return "knee extension";
    case PS_EX_KNEE_FLEX: return "knee flexion";
    case PS_EX_ANKLE_PF: return "ankle plantarflexion";
    case PS_EX_ANKLE_DF: return "ankle dorsiflexion";
    default: return "?";
    }
}
