/*
 * text_line.h - what the line-oriented readers of the command line
 * (config.h parameter files, scenario_file.h scenarios; table_io.h tables
 * use the byte-order-mark test on their first line) refuse in a line
 * before they parse it, so that a message never carries an invisible or
 * terminal-controlling byte and a binary or oddly saved file is named as
 * such instead of as a strange key or number:
 *   - a UTF-8 byte-order mark (EF BB BF) at the start of the file;
 *   - a control character anywhere in a line, comments included: a byte
 *     below 0x20 other than tab, or 0x7F (DEL), NUL included; a carriage
 *     return only as the last byte of a line (CR LF line ends).
 * Other bytes (UTF-8 text in comments) pass. No allocation, no state.
 */
#ifndef PS_TEXT_LINE_H
#define PS_TEXT_LINE_H

#include <stddef.h>

/* 1 when text[0..len) starts with the UTF-8 byte-order mark, else 0. */
int ps_text_has_bom(const char *text, size_t len);

/* The line [b, b + len) (without its '\n'): 0 when it holds no byte refused
 * above; else 1 with *column the 1-based column of the first one and what
 * it is in what[0..what_size) ("NUL byte", "carriage return (CR) inside the
 * line", "control character 0x1B"). */
int ps_text_bad_byte(const char *b, size_t len, size_t *column, char *what, size_t what_size);

/* 1 when the string s holds no byte refused above (a value safe to echo
 * in a message), else 0. */
int ps_text_echoable(const char *s);

#endif /* PS_TEXT_LINE_H */
