# The parts of make_chamfered_blocks.py: rectangular blocks and a plate
# chamfered at 45 degrees on every outer edge (so every corner is a small
# triangular facet meeting two 45-degree chamfer lines and two
# 35.3-degree triangle edges), some with holes and ports drilled after the
# chamfer, built with FreeCAD's OpenCASCADE kernel.
from brep_truth import Box, Cyl


def ChamferBox():
    b = Box(60, 40, 30)
    return b.makeChamfer(2.0, b.Edges)


def ChamferCube():
    b = Box(40, 40, 40)
    return b.makeChamfer(3.0, b.Edges)


def ChamferBlockHoles():
    # Four through holes, a blind bore from the top, a port through the
    # ends and a side port into it.
    b = Box(60, 40, 30)
    b = b.makeChamfer(2.5, b.Edges)
    for x, y, r in [(12, 10, 3), (48, 10, 3), (12, 30, 3), (48, 30, 3)]:
        b = b.cut(Cyl(r, 30, (x, y, 0)))
    b = b.cut(Cyl(6, 15, (30, 20, 15)))
    b = b.cut(Cyl(4, 60, (0, 20, 10), (1, 0, 0)))
    b = b.cut(Cyl(3, 20, (30, 0, 10), (0, 1, 0)))
    return b


def ChamferPlate():
    p = Box(80, 50, 8)
    p = p.makeChamfer(1.0, p.Edges)
    for x, y, r in [(10, 10, 3), (70, 10, 3), (10, 40, 3), (70, 40, 3), (40, 25, 8)]:
        p = p.cut(Cyl(r, 8, (x, y, 0)))
    return p


PARTS = [("chamfer_box", ChamferBox), ("chamfer_block_holes", ChamferBlockHoles),
         ("chamfer_plate", ChamferPlate), ("chamfer_cube", ChamferCube)]
