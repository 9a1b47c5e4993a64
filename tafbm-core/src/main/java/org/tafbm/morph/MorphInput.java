package org.tafbm.morph;

import org.locationtech.jts.geom.Coordinate;
import org.locationtech.jts.geom.CoordinateSequence;
import org.locationtech.jts.geom.Envelope;
import org.locationtech.jts.geom.Geometry;
import org.locationtech.jts.geom.MultiPolygon;
import org.locationtech.jts.geom.Polygon;
import org.locationtech.jts.operation.valid.IsValidOp;
import org.locationtech.jts.operation.valid.TopologyValidationError;
import org.tafbm.construction.Validity;
import org.tafbm.internal.Rings;

/**
 * The check every footprint passes where it enters a morph: what the strategies of this package accept, and the
 * {@link MorphInputException} (with its reason code) for what they do not. Front-ends call it to report bad
 * input before planning.
 */
public final class MorphInput {
    private MorphInput() {
    }

    /**
     * The polygon a morph works on: a {@code Polygon}, or the only part of a one-part {@code MultiPolygon}.
     *
     * @param role {@code "detailed"} or {@code "generalized"}: names the geometry in messages and reason codes
     * @throws MorphInputException null, empty, not polygonal, several parts, non-finite coordinates, invalid
     */
    public static Polygon polygon(Geometry g, String role) {
        return checked(g, role, null);
    }

    /**
     * {@link #polygon}; when shell is not null, shell[0] is set to the polygon's shell as {@code Rings.cleanCcw}
     * makes it where the check made it on the way (else left null), so a caller that needs it does not clean the
     * ring again.
     */
    private static Polygon checked(Geometry g, String role, Coordinate[][] shell) {
        if (g == null) {
            throw new MorphInputException("null-" + role, "The " + role + " geometry is null");
        }
        if (g.isEmpty()) {
            throw new MorphInputException("empty-" + role, "The " + role + " geometry is empty");
        }
        Geometry single = g;
        if (g instanceof MultiPolygon) {
            if (g.getNumGeometries() != 1) {
                throw new MorphInputException("multipart-" + role, "The " + role + " geometry is a MultiPolygon of "
                        + g.getNumGeometries() + " parts; a morph needs one polygon on each side");
            }
            single = g.getGeometryN(0);
        }
        if (!(single instanceof Polygon)) {
            throw new MorphInputException("not-polygonal-" + role,
                    "The " + role + " geometry is a " + g.getGeometryType() + ", not a Polygon");
        }
        Polygon p = (Polygon) single;
        // the rings in order, as p.getCoordinates() lists them, without copying them into one array
        for (int r = 0; r <= p.getNumInteriorRing(); r++) {
            finite((r == 0 ? p.getExteriorRing() : p.getInteriorRingN(r - 1)).getCoordinateSequence(), role);
        }
        if (p.getNumInteriorRing() == 0 && p.getExteriorRing().getNumPoints() <= Validity.SCAN_LIMIT) {
            Coordinate[] clean = Rings.cleanCcw(p.getExteriorRing());
            if (shell != null) {
                shell[0] = clean;
            }
            if (Validity.isSimpleCcwRing(closedView(clean))) {
                return p; // the common case, without IsValidOp's cost: a simple ring once repeated points are dropped
            }
        }
        if (p.getNumInteriorRing() > 0 && validWithHoles(p) && p.getArea() > 0) {
            return p; // the fast test is stricter than IsValidOp (rings may not touch), never looser
        }
        TopologyValidationError err = new IsValidOp(p).getValidationError();
        if (err != null) {
            throw new MorphInputException("invalid-" + role,
                    "The " + role + " polygon is invalid: " + err.getMessage() + " at " + err.getCoordinate());
        }
        if (p.getArea() <= 0) {
            throw new MorphInputException("zero-area-" + role, "The " + role + " polygon has zero area");
        }
        return p;
    }

    /**
     * The cleaned ring closed for the simplicity test: {@code Rings.closed(clean, true)}, sharing clean's vertices
     * instead of copying them where that keeps them in order (positive area; the test only reads them).
     */
    private static Coordinate[] closedView(Coordinate[] clean) {
        if (!(clean.length >= 3 && Rings.signedArea(clean) > 0)) {
            return Rings.closed(clean, true);
        }
        Coordinate[] r = java.util.Arrays.copyOf(clean, clean.length + 1);
        r[clean.length] = clean[0];
        return r;
    }

    private static void finite(CoordinateSequence s, String role) {
        for (int i = 0; i < s.size(); i++) {
            double x = s.getX(i);
            double y = s.getY(i);
            if (!Double.isFinite(x) || !Double.isFinite(y)) {
                throw new MorphInputException("non-finite-" + role,
                        "The " + role + " polygon has a non-finite coordinate (" + x + " " + y + ")");
            }
        }
    }

    /**
     * Whether a polygon with holes passes {@link Validity#isValidPolygon} with repeated points dropped (which JTS
     * accepts and that test does not): its "valid" is also JTS's; a "false" is left to {@link IsValidOp}.
     */
    private static boolean validWithHoles(Polygon p) {
        Coordinate[] shell = Rings.openCcw(p.getExteriorRing());
        if (shell.length < 3) {
            return false;
        }
        Coordinate[][] holes = new Coordinate[p.getNumInteriorRing()][];
        for (int i = 0; i < holes.length; i++) {
            Coordinate[] h = Rings.openCcw(p.getInteriorRingN(i));
            if (h.length < 3) {
                return false;
            }
            holes[i] = Rings.closed(h, false);
        }
        return Validity.isValidPolygon(Rings.closed(shell, true), holes, p.getFactory());
    }

    /**
     * {@link #polygon}, and a span the morphs' arithmetic can carry ({@link #MAX_SPAN}): what both strategies
     * check. Measures that work in a ring's own frame (the turning function distance) need only
     * {@link #polygon}.
     *
     * @throws MorphInputException as {@link #polygon}, or {@code too-large-*} / {@code too-small-*}
     */
    public static Polygon forMorph(Geometry g, String role) {
        return forMorph(g, role, null);
    }

    /** {@link #forMorph}, handing back the cleaned shell where the check made it (see {@link #checked}). */
    static Polygon forMorph(Geometry g, String role, Coordinate[][] shell) {
        if (g != null && !g.isEmpty()) {
            Envelope e = g.getEnvelopeInternal();
            if (Double.isFinite(e.getMinX()) && Double.isFinite(e.getMaxX()) && Double.isFinite(e.getMinY())
                    && Double.isFinite(e.getMaxY())) {
                checkSize(e, role); // first: an underflowing span also reads as zero area
            }
        }
        return checked(g, role, shell);
    }

    /** Spans beyond this (map units) overflow the products of the area and turning tests. */
    public static final double MAX_SPAN = 1e150;

    /**
     * Far-out coordinates with an ordinary span are fine (every area and turn is taken relative to a vertex of
     * the ring); a span whose square overflows a double is not, and nor is one so small that its square
     * underflows: a reason code, not an exception from deep inside the construction (the command line scales
     * such footprints by a power of two before planning).
     */
    private static void checkSize(Envelope e, String role) {
        double span = Math.max(e.getWidth(), e.getHeight());
        if (!(span <= MAX_SPAN)) {
            throw new MorphInputException("too-large-" + role, "The " + role + " polygon spans " + span
                    + " map units; more than " + MAX_SPAN + " overflows the morph's arithmetic (scale it first)");
        }
        if (span > 0 && span < 1 / MAX_SPAN) {
            throw new MorphInputException("too-small-" + role, "The " + role + " polygon spans " + span
                    + " map units; less than " + (1 / MAX_SPAN)
                    + " underflows the morph's arithmetic (scale it first)");
        }
    }
}
