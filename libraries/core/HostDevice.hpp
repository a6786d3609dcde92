#pragma once
// MPS_HD marks a function as callable from host and device code: the physics is written once and
// looped on the CPU or launched on the GPU (architecture.md, "One formula, two backends").
#if defined(__CUDACC__)
#define MPS_HD __host__ __device__
#else
#define MPS_HD
#endif
