package org.tafbm.bench.internal;

import java.util.ArrayList;
import java.util.List;
import org.locationtech.jts.algorithm.MinimumAreaRectangle;
import org.locationtech.jts.geom.Coordinate;
import org.locationtech.jts.geom.GeometryFactory;
import org.locationtech.jts.geom.Polygon;

/**
 * Synthetic rectilinear footprints of a chosen vertex count, for the vertex-count series: a square whose four
 * sides carry 1 m × 1 m teeth (crenellations), 1 m apart, starting 2 m from each corner, teeth dealt round-robin
 * to the sides; when the count is 2 mod 4 the first corner has a 1 m notch. The detail size stays that of a real
 * 1:10k footprint and the building grows with the count, as real large buildings do.
 *
 * <p>Two generalizations: {@link #rectangle(int)}, the minimum-area rectangle of the footprint (4 vertices: the
 * coarsest generalization), and {@link #coarse(int)}, the same square whose teeth are merged in groups of ten (the
 * first five of each group become one tooth, the other five are dropped; no notch), so it has about a tenth of the
 * vertices and matching has work that grows with both rings.
 *
 * <p>All are valid and counter-clockwise; coordinates are exact integers in metres.
 */
public final class Crenellation {
    private static final int MARGIN = 2;
    private static final int GROUP = 10;
    private static final GeometryFactory FACTORY = new GeometryFactory();

    private Crenellation() {
    }

    /**
     * The detailed footprint of exactly {@code vertices} vertices.
     *
     * @throws IllegalArgumentException unless vertices is even and at least 4
     */
    public static Polygon detailed(int vertices) {
        int[] teeth = teeth(vertices);
        boolean notch = (vertices - 4) % 4 == 2;
        return build(teeth, side(teeth), 1, notch);
    }

    /** The detailed footprint's teeth merged in groups of ten (see the class doc). */
    public static Polygon coarse(int vertices) {
        int[] teeth = teeth(vertices);
        return build(teeth, side(teeth), GROUP, false);
    }

    /** The minimum-area rectangle of {@link #detailed(int)}. */
    public static Polygon rectangle(int vertices) {
        return (Polygon) MinimumAreaRectangle.getMinimumRectangle(detailed(vertices));
    }

    private static int[] teeth(int vertices) {
        if (vertices < 4 || vertices % 2 != 0) {
            throw new IllegalArgumentException("A rectilinear footprint has an even number ≥ 4 of vertices, not "
                    + vertices);
        }
        int total = (vertices - 4) / 4; // each tooth adds 4 vertices; a notch adds the remaining 2
        int[] perSide = new int[4];
        for (int s = 0; s < 4; s++) {
            perSide[s] = total / 4 + (s < total % 4 ? 1 : 0);
        }
        return perSide;
    }

    private static int side(int[] teeth) {
        int max = 0;
        for (int t : teeth) {
            max = Math.max(max, t);
        }
        return 2 * max + 2 * MARGIN;
    }

    private static Polygon build(int[] teeth, int length, int group, boolean notch) {
        int[][] corner = {{0, 0}, {length, 0}, {length, length}, {0, length}};
        int[][] dir = {{1, 0}, {0, 1}, {-1, 0}, {0, -1}};
        List<Coordinate> ring = new ArrayList<>();
        for (int s = 0; s < 4; s++) {
            int cx = corner[s][0];
            int cy = corner[s][1];
            int dx = dir[s][0];
            int dy = dir[s][1];
            int ox = dy; // outward normal: the right of the direction of travel on a counter-clockwise ring
            int oy = -dx;
            if (s == 0 && notch) { // the unit square at the first corner is cut away
                ring.add(new Coordinate(0, 1));
                ring.add(new Coordinate(1, 1));
                ring.add(new Coordinate(1, 0));
            } else {
                ring.add(new Coordinate(cx, cy));
            }
            int n = teeth[s];
            for (int first = 0; first < n; first += group) {
                int last = group == 1 ? first : Math.min(first + group / 2 - 1, n - 1);
                int t0 = MARGIN + 2 * first;
                int t1 = MARGIN + 2 * last + 1;
                ring.add(new Coordinate(cx + t0 * dx, cy + t0 * dy));
                ring.add(new Coordinate(cx + t0 * dx + ox, cy + t0 * dy + oy));
                ring.add(new Coordinate(cx + t1 * dx + ox, cy + t1 * dy + oy));
                ring.add(new Coordinate(cx + t1 * dx, cy + t1 * dy));
            }
        }
        ring.add(ring.get(0).copy());
        return FACTORY.createPolygon(ring.toArray(new Coordinate[0]));
    }
}
