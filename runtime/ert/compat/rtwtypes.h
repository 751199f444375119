/* vmsim clean-room fallback for Embedded Coder's rtwtypes.h.
 *
 * Written from the documented type names (Embedded Coder "rtwtypes.h" data type reference); no
 * MathWorks file was copied. Embedded Coder normally generates rtwtypes.h next to model.c; since
 * R2023a it can omit it ("Use C data types with fixed-width integers"). A model folder's own
 * rtwtypes.h wins over this one: the model's files include it from their own folder, vmsim's
 * compat headers with angle brackets (the include path's first one, and the model's folder comes
 * before this one). Should a model's own one be processed before this file anyway, its guard
 * (RTWTYPES_H, or __RTWTYPES_H__ in older releases) keeps this one out, and this file sets both,
 * so one set of definitions is ever seen.
 * Assumes an LP64 or ILP32 target with IEEE-754 float/double (every vmsim target). */
#if !defined(VMSIM_ERT_COMPAT_RTWTYPES_H) && !defined(RTWTYPES_H) && !defined(__RTWTYPES_H__)
#define VMSIM_ERT_COMPAT_RTWTYPES_H
#define RTWTYPES_H
#define __RTWTYPES_H__

#include <stddef.h>
#include <stdint.h>

#ifndef __cplusplus
#include <stdbool.h>
#endif

typedef int8_t int8_T;
typedef uint8_t uint8_T;
typedef int16_t int16_T;
typedef uint16_t uint16_T;
typedef int32_t int32_T;
typedef uint32_t uint32_T;
typedef int64_t int64_T;
typedef uint64_t uint64_T;
typedef float real32_T;
typedef double real64_T;

typedef double real_T;
typedef double time_T;
typedef unsigned char boolean_T;
typedef int int_T;
typedef unsigned int uint_T;
typedef unsigned long ulong_T;
typedef unsigned long long ulonglong_T;
typedef char char_T;
typedef unsigned char uchar_T;
typedef char_T byte_T;
typedef void* pointer_T;

typedef struct {
  real32_T re, im;
} creal32_T;
typedef struct {
  real64_T re, im;
} creal64_T;
typedef struct {
  real_T re, im;
} creal_T;

#ifndef TRUE
#define TRUE (1U)
#endif
#ifndef FALSE
#define FALSE (0U)
#endif

#define MAX_int8_T ((int8_T)(127))
#define MIN_int8_T ((int8_T)(-128))
#define MAX_uint8_T ((uint8_T)(255U))
#define MAX_int16_T ((int16_T)(32767))
#define MIN_int16_T ((int16_T)(-32768))
#define MAX_uint16_T ((uint16_T)(65535U))
#define MAX_int32_T ((int32_T)(2147483647))
#define MIN_int32_T ((int32_T)(-2147483647 - 1))
#define MAX_uint32_T ((uint32_T)(0xFFFFFFFFU))
#define MAX_int64_T ((int64_T)(9223372036854775807LL))
#define MIN_int64_T ((int64_T)(-9223372036854775807LL - 1LL))
#define MAX_uint64_T ((uint64_T)(0xFFFFFFFFFFFFFFFFULL))

#endif /* !VMSIM_ERT_COMPAT_RTWTYPES_H && !RTWTYPES_H && !__RTWTYPES_H__ */
