# The parts of make_turned_chamfers.py: turned parts whose rims are
# chamfered (cones revolved from an exact profile, so every chamfer is a
# true cone meeting its faces along circles), some cut into arcs by radial
# slots, built with FreeCAD's OpenCASCADE kernel. A chamfer of A degrees
# (to the end face) meets the end face at A and the cylinder at 90 - A.
import math

import FreeCAD as App
import Part

from brep_truth import Box


def Revolved(profile):
    """A solid of revolution about z from a closed (r, z) polygon."""
    pts = [App.Vector(r, 0, z) for r, z in profile]
    pts.append(pts[0])
    face = Part.Face(Part.makePolygon(pts))
    return face.revolve(App.Vector(0, 0, 0), App.Vector(0, 0, 1), 360)


def Ring(ro, ri, h, rim, rim_deg, bore, bore_deg, bottom=True):
    """A ring, its outer rims chamfered `rim` radially at rim_deg to the
    end faces (both ends, or the top only), its bore `bore` radially at
    bore_deg (top only when bottom is False)."""
    tr, tb = rim * math.tan(math.radians(rim_deg)), bore * math.tan(math.radians(bore_deg))
    p = [(ri + bore, 0) if bottom and bore > 0 else (ri, 0)]
    p += [(ro - rim, 0), (ro, tr)] if bottom else [(ro, 0)]
    p += [(ro, h - tr), (ro - rim, h)] if rim > 0 else [(ro, h)]
    p += [(ri + bore, h), (ri, h - tb)] if bore > 0 else [(ri, h)]
    p += [(ri, tb)] if bottom and bore > 0 else [(ri, 0)]
    return Revolved(p)


def Slots(shape, n, width, depth, ro, h, phase=0.0):
    """Cuts n radial slots across the top, each `width` wide, `depth` deep."""
    for k in range(n):
        s = Box(ro + 2, width, depth + 1, (0, -width / 2, h - depth))
        s.rotate(App.Vector(0, 0, 0), App.Vector(0, 0, 1), phase + 360.0 * k / n)
        shape = shape.cut(s)
    return shape


def SlottedNut30x4():
    # A slotted round nut: 30-deg rims both ends, four slots, 30-deg bore
    # chamfer (its bore line is the 60-deg chamfer circle on a cylinder).
    r = Ring(18, 14.5, 10, 1.0, 30, 0.6, 60)
    return Slots(r, 4, 4, 3, 18, 10, 45)


def SlottedNut45x6():
    r = Ring(16, 9, 8, 1.0, 45, 0.8, 45)
    return Slots(r, 6, 3, 2.5, 16, 8, 15)


def SlottedNut30x8():
    # Thin walled: the end face between the chamfers is about as wide as
    # the rim chamfer.
    r = Ring(22, 19, 7, 0.9, 30, 0.7, 45)
    return Slots(r, 8, 3.5, 2.5, 22, 7)


def SlottedNut30x2():
    r = Ring(14, 7, 8, 1.0, 30, 0.6, 45)
    return Slots(r, 2, 3, 2, 14, 8)


def ChamferedRing():
    # No slots: 30-deg rims both ends, 45-deg bore chamfers.
    return Ring(18, 10, 8, 1.2, 30, 0.8, 45)


def TubeEnd():
    # A turned fitting's thread end: a tube with a 30-deg entry chamfer on
    # the outer rim and a 45-deg bore chamfer at the top end only, a
    # shoulder below.
    top = Ring(7, 4.5, 14, 0.9, 30, 0.7, 45, bottom=False)
    top.translate(App.Vector(0, 0, 6))
    base = Ring(11, 4.5, 6, 0, 0, 0, 0)
    return top.fuse(base).removeSplitter()


PARTS = [("slotted_nut_30x4", SlottedNut30x4), ("slotted_nut_45x6", SlottedNut45x6),
         ("slotted_nut_30x8", SlottedNut30x8), ("slotted_nut_30x2", SlottedNut30x2),
         ("chamfered_ring", ChamferedRing), ("tube_end", TubeEnd)]
