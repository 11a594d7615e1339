/* error.c - ps_strerror(): the phrases of pedalsim/error.h. */
#include "pedalsim/error.h"

const char *ps_strerror(int code)
{
    switch (code) {
    case PS_OK: return "ok";
    case PS_ERR_ARG: return "invalid argument";
    case PS_ERR_RANGE: return "value out of range";
    case PS_ERR_NONFINITE: return "non-finite value";
    case PS_ERR_SINGULAR: return "singular system or kinematic singularity";
    case PS_ERR_STATE: return "invalid state for this call";
    case PS_ERR_LENGTH: return "wrong length";
    case PS_ERR_CRC: return "checksum mismatch";
    case PS_ERR_STALE: return "stale or repeated alive counter";
    case PS_ERR_UNKNOWN: return "unknown identifier";
    case PS_ERR_FORMAT: return "malformed input";
    case PS_ERR_MISMATCH: return "data made for another model or parameter set";
    case PS_ERR_FULL: return "full";
    case PS_ERR_EMPTY: return "empty";
    case PS_ERR_GROUND: return "the bicycle tipped over (frame or rider below the track)";
    default: return "unknown error";
    }
}
