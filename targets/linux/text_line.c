/* text_line.c - bytes a text line may not hold (text_line.h). */
#include "text_line.h"

#include <stdio.h>
#include <string.h>

int ps_text_has_bom(const char *text, size_t len)
{
    return len >= 3 && (unsigned char)text[0] == 0xEFu && (unsigned char)text[1] == 0xBBu &&
           (unsigned char)text[2] == 0xBFu;
}

int ps_text_bad_byte(const char *b, size_t len, size_t *column, char *what, size_t what_size)
{
    size_t i;
    for (i = 0; i < len; i++) {
        const unsigned char c = (unsigned char)b[i];
        if ((c >= 0x20u && c != 0x7Fu) || c == '\t' || (c == '\r' && i + 1 == len)) {
            continue;
        }
        *column = i + 1;
        if (c == 0u) {
            (void)snprintf(what, what_size, "NUL byte");
        } else if (c == '\r') {
            (void)snprintf(what, what_size, "carriage return (CR) inside the line");
        } else {
            (void)snprintf(what, what_size, "control character 0x%02X", (unsigned)c);
        }
        return 1;
    }
    return 0;
}

int ps_text_echoable(const char *s)
{
    char what[48];
    size_t column = 0;
    return ps_text_bad_byte(s, strlen(s), &column, what, sizeof what) == 0;
}
