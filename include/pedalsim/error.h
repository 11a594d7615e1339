/*
 * pedalsim/error.h - the one error convention of the core.
 *
 * Every fallible core function returns an int: PS_OK (0) on success or one
 * of the negative codes below. A core function that does not return int
 * cannot fail by contract. Arguments are checked at the API boundary;
 * internal invariants use PS_ASSERT (pedalsim/assert.h).
 *
 * ps_strerror() turns a code into a short English phrase (static storage,
 * never NULL) so hosted front ends can print it; the core itself prints
 * nothing.
 */
#ifndef PEDALSIM_ERROR_H
#define PEDALSIM_ERROR_H

#define PS_OK 0
#define PS_ERR_ARG (-1)        /* NULL pointer or invalid argument            */
#define PS_ERR_RANGE (-2)      /* value outside its documented range          */
#define PS_ERR_NONFINITE (-3)  /* NaN or infinity where a finite value is due */
#define PS_ERR_SINGULAR (-4)   /* singular system / kinematic singularity     */
#define PS_ERR_STATE (-5)      /* call not valid in the object's state        */
#define PS_ERR_LENGTH (-6)     /* wrong length (frame DLC, buffer size)       */
#define PS_ERR_CRC (-7)        /* checksum mismatch                           */
#define PS_ERR_STALE (-8)      /* alive counter repeated or out of sequence   */
#define PS_ERR_UNKNOWN (-9)    /* unknown identifier, key or name             */
#define PS_ERR_FORMAT (-10)    /* malformed text or table                     */
#define PS_ERR_MISMATCH (-11)  /* data made for another model/parameter set   */
#define PS_ERR_FULL (-12)      /* ring or queue full                          */
#define PS_ERR_EMPTY (-13)     /* ring or queue empty                         */
#define PS_ERR_GROUND (-14)    /* track: the frame or rider below the track   */

/* Short description of a code; "unknown error" for codes not listed. */
const char *ps_strerror(int code);

#endif /* PEDALSIM_ERROR_H */
