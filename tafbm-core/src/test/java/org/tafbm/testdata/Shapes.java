package org.tafbm.testdata;

import java.util.ArrayList;
import java.util.List;
import org.locationtech.jts.geom.Coordinate;
import org.locationtech.jts.geom.Geometry;
import org.locationtech.jts.geom.LineString;
import org.locationtech.jts.geom.Point;
import org.locationtech.jts.geom.Polygon;
import org.locationtech.jts.io.ParseException;
import org.locationtech.jts.io.WKTReader;

/** Geometry helpers for tests: WKT, corner angles, side directions, region Hausdorff distance. */
public final class Shapes {
    private Shapes() {
    }

    public static Geometry wkt(String wkt) {
        try {
            return new WKTReader(NlsPairs.FACTORY).read(wkt);
        } catch (ParseException e) {
            throw new IllegalArgumentException(e);
        }
    }

    public static Polygon polygon(String wkt) {
        return (Polygon) wkt(wkt);
    }

    /**
     * Whether two polygons are the same shape up to tol: the same number of rings and of distinct vertices per
     * ring (after JTS normalization), and a Hausdorff distance of at most tol between them. Used where a start
     * vertex or rounding makes equalsExact after normalize() pick different first vertices.
     */
    public static boolean sameShape(Polygon a, Polygon b, double tol) {
        Polygon x = (Polygon) a.copy();
        Polygon y = (Polygon) b.copy();
        x.normalize();
        y.normalize();
        if (x.getNumInteriorRing() != y.getNumInteriorRing()
                || x.getExteriorRing().getNumPoints() != y.getExteriorRing().getNumPoints()) {
            return false;
        }
        for (int i = 0; i < x.getNumInteriorRing(); i++) {
            if (x.getInteriorRingN(i).getNumPoints() != y.getInteriorRingN(i).getNumPoints()) {
                return false;
            }
        }
        return hausdorffEqual(x, y, tol);
    }

    private static boolean hausdorffEqual(Polygon x, Polygon y, double tol) {
        return org.locationtech.jts.algorithm.distance.DiscreteHausdorffDistance.distance(x, y) <= tol
                && org.locationtech.jts.algorithm.distance.DiscreteHausdorffDistance.distance(x.getBoundary(),
                        y.getBoundary()) <= tol;
    }

    /**
     * The largest deviation (degrees) of a corner from a right angle, over all rings, ignoring collinear vertices
     * (a corner of ~0° turn) and sides shorter than minSide (merged into their neighbours by skipping them).
     */
    public static double maxCornerDeviation(Polygon p, double minSide) {
        double worst = 0;
        for (int r = 0; r <= p.getNumInteriorRing(); r++) {
            LineString ring = r == 0 ? p.getExteriorRing() : p.getInteriorRingN(r - 1);
            List<Double> dirs = directions(ring, minSide);
            for (int i = 0; i < dirs.size(); i++) {
                double t = Math.toDegrees(dirs.get((i + 1) % dirs.size()) - dirs.get(i));
                t = ((t % 360) + 540) % 360 - 180;
                double dev = Math.min(Math.abs(Math.abs(t) - 90), Math.abs(t));
                worst = Math.max(worst, dev);
            }
        }
        return worst;
    }

    /** Whether every corner is within tol degrees of 90° (collinear vertices ignored). */
    public static boolean isRectilinear(Polygon p, double tolDegrees) {
        return maxCornerDeviation(p, 0) <= tolDegrees;
    }

    /** Directions (radians) of the ring's sides at least minSide long. */
    public static List<Double> directions(LineString ring, double minSide) {
        Coordinate[] c = ring.getCoordinates();
        List<Double> dirs = new ArrayList<>();
        for (int i = 0; i + 1 < c.length; i++) {
            double dx = c[i + 1].x - c[i].x;
            double dy = c[i + 1].y - c[i].y;
            if (Math.hypot(dx, dy) > minSide) {
                dirs.add(Math.atan2(dy, dx));
            }
        }
        return dirs;
    }

    /** The smallest angle (degrees) between two directions, taken as undirected lines. */
    public static double lineAngle(double a, double b) {
        double d = Math.toDegrees(Math.abs(a - b)) % 180;
        return Math.min(d, 180 - d);
    }

    /**
     * The Hausdorff distance between two polygons as point sets (closed regions): a point inside the other polygon
     * is at distance 0. Computed on the vertices and on the sides densified to the given spacing. Unlike JTS's
     * DiscreteHausdorffDistance, which measures between boundaries, this does not jump when a hole is born as a
     * point inside the polygon.
     */
    public static double regionHausdorff(Polygon a, Polygon b, double spacing) {
        return Math.max(directed(a, b, spacing), directed(b, a, spacing));
    }

    private static double directed(Polygon from, Polygon to, double spacing) {
        double worst = 0;
        org.locationtech.jts.algorithm.locate.IndexedPointInAreaLocator in =
                new org.locationtech.jts.algorithm.locate.IndexedPointInAreaLocator(to);
        Geometry boundary = to.getBoundary();
        for (int r = 0; r <= from.getNumInteriorRing(); r++) {
            Coordinate[] c = (r == 0 ? from.getExteriorRing() : from.getInteriorRingN(r - 1)).getCoordinates();
            for (int i = 0; i + 1 < c.length; i++) {
                double len = c[i].distance(c[i + 1]);
                int steps = Math.max(1, (int) Math.ceil(len / spacing));
                for (int s = 0; s < steps; s++) {
                    double f = (double) s / steps;
                    Coordinate q = new Coordinate(c[i].x + f * (c[i + 1].x - c[i].x), c[i].y + f * (c[i + 1].y
                            - c[i].y));
                    if (in.locate(q) != org.locationtech.jts.geom.Location.EXTERIOR) {
                        continue;
                    }
                    Point pt = from.getFactory().createPoint(q);
                    worst = Math.max(worst, boundary.distance(pt));
                }
            }
        }
        return worst;
    }
}
