// Internal: the one table of instruction-set builds. Every kernel that is compiled once per
// instruction set (the P4P batch kernel, the Horn batch kernel, the TinySolver refinement, the MSAC
// score, E3Q3's elimination, its P3P) has a column here; the path chosen at run time (P4P_BATCH_AUTO, setP4PBatchPath,
// POLY4_BATCH_PATH) is a row. A new kernel adds a column, a new instruction set adds a row. The
// table sits above batch/ and refine/, whose builds register here; neither includes the other.
#ifndef OPENCV_POLY4_DISPATCH_KERNEL_TABLE_HPP
#define OPENCV_POLY4_DISPATCH_KERNEL_TABLE_HPP

#include <opencv2/core.hpp>

#include "batch/e3q3_kernel.hpp"
#include "batch/horn_kernel.hpp"
#include "batch/p3p_kernel.hpp"
#include "batch/p4p_kernel.hpp"
#include "batch/score_kernel.hpp"
#include "refine/refine.hpp"

namespace cv { namespace poly4 { namespace detail {

typedef void (*P4PBatchKernel)(const P4PBatchKernelArgs&);
typedef void (*HornBatchKernel)(const HornBatchKernelArgs&);
typedef void (*MsacKernel)(MsacKernelArgs&);
typedef void (*E3Q3EliminationKernel)(const E3Q3EliminationArgs&);
typedef void (*P3PBatchKernel)(const P3PBatchKernelArgs&);
typedef int (*RefineTinyKernel)(const Vec3d* P, const Vec2d* p, int n, const CameraModel& cam, Matx33d& R, Vec3d& t,
                                const RefineSettings& s, double* squaredError, bool* stopped);

//! One row of the table: the builds of every kernel for one path (a P4PBatchPath).
struct InstructionSetKernels
{
    int path;                 //!< the P4PBatchPath of this row
    P4PBatchKernel p4p;       //!< the Lehavi-Osserman batch kernel
    HornBatchKernel horn;     //!< Horn's batch kernel; null: every row goes to the scalar Horn
    RefineTinyKernel refine;  //!< the TinySolver refinement (its AVX2 + FMA build on the AVX2 and AVX-512 rows)
    MsacKernel msac;          //!< the RANSAC's truncated score of one pose over many points
    E3Q3EliminationKernel e3q3;  //!< E3Q3's case VIII elimination to M(x) and det M(x)
    P3PBatchKernel p3p;          //!< P3P on E3Q3 (rows it leaves get count -1: the scalar solver's)
};

//! The row of the path a batch of `count` rows runs on now (AUTO resolved; see P4P_BATCH_AUTO).
const InstructionSetKernels& kernelsFor(int count);

//! Runs the P4P kernel of the current path on one contiguous range, then sorts the solutions of each
//! tuple best first. Single-threaded; the caller splits large batches.
void runP4PBatch(const P4PBatchKernelArgs& args);

//! E3Q3's case VIII elimination of a range on the current path. Single-threaded.
void runE3Q3Elimination(const E3Q3EliminationArgs& args);

//! P3P on E3Q3 for a range on the current path, the rows the kernel leaves by e3q3::solveP3P.
//! Single-threaded.
void runP3PBatch(const P3PBatchKernelArgs& args);

//! Horn's poses of a range on the current path; rows the kernel leaves unsolved go to the scalar
//! absoluteOrientationHorn (a row it cannot solve either, or whose object or camera points coincide,
//! gets zeros and solved = 0). Single-threaded.
void runHornBatch(const HornBatchKernelArgs& args);

}}}  // namespace cv::poly4::detail

#endif
