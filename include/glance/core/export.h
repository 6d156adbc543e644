// glance/core/export.h — GLANCE_API marks what libglance exports; everything else is hidden
// (the library is built with -fvisibility=hidden, so `nm -D --defined-only` lists the API only).
#pragma once

#if defined(GLANCE_STATIC) || !defined(__GNUC__)
#define GLANCE_API
#else
#define GLANCE_API __attribute__((visibility("default")))
#endif
