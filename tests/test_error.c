/* test_error.c - the error convention: every code has its own phrase. */
#include <string.h>

#include "pedalsim/error.h"
#include "ps_test.h"

static void codes_have_distinct_phrases(void)
{
    int a, b;
    for (a = PS_ERR_GROUND; a <= PS_OK; a++) {
        PS_CHECK(ps_strerror(a) != NULL);
        PS_CHECK(strcmp(ps_strerror(a), "unknown error") != 0);
        for (b = a + 1; b <= PS_OK; b++) {
            PS_CHECK(strcmp(ps_strerror(a), ps_strerror(b)) != 0);
        }
    }
    PS_CHECK(strcmp(ps_strerror(-1000), "unknown error") == 0);
    PS_CHECK(strcmp(ps_strerror(7), "unknown error") == 0);
}

int main(void)
{
    PS_RUN(codes_have_distinct_phrases);
    return ps_test_summary("error");
}
