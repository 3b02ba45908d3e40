#include "precomp.hpp"
#include "p4p_pose.hpp"
#include "absolute_orientation.hpp"

namespace cv { namespace poly4 { namespace detail {

int p4pPoseCandidates(const Vec3d P[4], const Vec3d rays[4], std::vector<PoseCandidate>& out, int combosPerChoice,
                      int polishIterations)
{
    int added = 0;
    for (int axis = 0; axis < 4; axis++)
    {
        // keep the cyclic order of the other three; `axis` becomes index 3
        Vec3d Pp[4], Lp[4], u[4];
        for (int i = 0; i < 4; i++)
        {
            const int src = (axis + 1 + i) % 4;
            Pp[i] = P[src];
            Lp[i] = rays[src];
            u[i] = Lp[i] * (1.0 / norm(Lp[i]));
        }
        P4PInvariants inv;
        if (!computeP4PInvariants(Pp, Lp, inv))
            continue;
        double z[16][4], res[16];
        const int count = solveP4PDepths(inv, z, res, combosPerChoice, polishIterations);
        const double scale = std::sqrt(inv.scale2);
        for (int s = 0; s < count; s++)
        {
            // camera-frame points: z_i is the depth along L_3, so the distance along u_i is z_i / cos_i
            Vec3d X[4];
            bool inFront = z[s][3] > 0;
            for (int i = 0; i < 3 && inFront; i++)
            {
                const double along = z[s][i] / inv.cosines[i];
                inFront = along > 0;
                X[i] = u[i] * (along * scale);
            }
            if (!inFront)
                continue;
            X[3] = u[3] * (z[s][3] * scale);
            PoseCandidate c;
            if (!absoluteOrientationHorn(Pp, X, 4, c.R, c.t))
                continue;
            out.push_back(c);
            added++;
        }
    }
    return added;
}

}}}  // namespace cv::poly4::detail
