#ifndef RIDGELINE_CORE_FAR_RIMS_H_
#define RIDGELINE_CORE_FAR_RIMS_H_

#include <vector>

#include "core/edge_across.h"
#include "core/tri_mesh.h"

namespace ridgeline {

// Does the rival `far`, found across edge e on one side (edge_across.h),
// count for nothing in crisp's contrast (core/edge_contrast.h)? It does not
// when the band between is at least kFarRimAspect times as wide as e's
// straight line is long (StraightLineLength, by `face_angle`) and the
// neighbour on the other side, `other`, is a theta_u-strong crease
// (`upper`), apart from e when `apart_strong` (SharesVertex).
//
// Why. A tessellation of a smooth surface cuts it into facets no wider
// across a facet line than the line is long, or it is developable and its
// lines run the surface's length (a cylinder's rulings): either way the
// next facet line lies within a few line lengths. A like crease beyond a
// band many line lengths wide lies across a plane: a disk's rim cut into
// short edges sees its own far rim across the disk, as sharp as itself
// (the knob's 15-degree top circle: edges 2.2 long, its far rim 17.9
// away, the cone's sharp lower edge 6.0-6.3 away on the other side; the
// width rule's factor 3 between the sides reads 2.85-2.97 there). The
// strong crease on the other side is what tells such a rim from a facet
// line of a low, coarse cylinder (a washer's wall: short lines, wide
// facets), whose other side is one more facet line; and those are flattened
// as smooth-turning anyway. O(line length) when asked.
bool FarAcrossPlane(const TriMesh& mesh, const std::vector<double>& face_angle,
                    int e, const edge_across::Neighbour& far,
                    const edge_across::Neighbour& other, double upper,
                    bool apart_strong);

}  // namespace ridgeline

#endif  // RIDGELINE_CORE_FAR_RIMS_H_
