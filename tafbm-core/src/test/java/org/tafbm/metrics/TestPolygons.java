package org.tafbm.metrics;

import java.util.ArrayList;
import java.util.List;
import net.jqwik.api.Arbitraries;
import net.jqwik.api.Arbitrary;
import net.jqwik.api.Combinators;
import org.locationtech.jts.geom.Coordinate;
import org.locationtech.jts.geom.Geometry;
import org.locationtech.jts.geom.GeometryFactory;
import org.locationtech.jts.geom.Polygon;
import org.locationtech.jts.geom.util.AffineTransformation;
import org.locationtech.jts.io.ParseException;
import org.locationtech.jts.io.WKTReader;
import org.tafbm.io.PairsCsv;

/** Shared test helpers: WKT, the bundled NLS pairs, ring edits, random simple polygons. */
public final class TestPolygons {
    public static final GeometryFactory FACTORY = new GeometryFactory();

    private TestPolygons() {
    }

    /** One bundled NLS pair, parsed. */
    public record NlsPair(String id, Polygon a, Polygon b) {
    }

    private static List<NlsPair> nls;

    /** The 574 pairs of /nls-helsinki/pairs-50k.csv, read once. */
    public static synchronized List<NlsPair> nlsPairs() {
        if (nls == null) {
            WKTReader r = new WKTReader();
            List<NlsPair> out = new ArrayList<>();
            for (PairsCsv.Row row : PairsCsv.readResource(TestPolygons.class, "/nls-helsinki/pairs-50k.csv")) {
                try {
                    out.add(new NlsPair(row.id(), (Polygon) r.read(row.wktDetailed()),
                            (Polygon) r.read(row.wktGeneralized())));
                } catch (ParseException e) {
                    throw new IllegalStateException("line " + row.line() + ": " + e.getMessage(), e);
                }
            }
            nls = List.copyOf(out);
        }
        return nls;
    }

    public static Polygon wkt(String text) {
        try {
            return (Polygon) new WKTReader().read(text);
        } catch (ParseException e) {
            throw new IllegalArgumentException(e);
        }
    }

    /** The same polygon with every ring starting {@code shift} vertices later. */
    public static Polygon startAt(Polygon p, int shift) {
        return FACTORY.createPolygon(FACTORY.createLinearRing(shiftRing(p.getExteriorRing().getCoordinates(), shift)),
                holes(p, shift, false));
    }

    /** The same polygon with every ring reversed. */
    public static Polygon reversed(Polygon p) {
        return (Polygon) p.reverse();
    }

    private static org.locationtech.jts.geom.LinearRing[] holes(Polygon p, int shift, boolean reverse) {
        org.locationtech.jts.geom.LinearRing[] h = new org.locationtech.jts.geom.LinearRing[p.getNumInteriorRing()];
        for (int i = 0; i < h.length; i++) {
            h[i] = FACTORY.createLinearRing(shiftRing(p.getInteriorRingN(i).getCoordinates(), shift));
        }
        return h;
    }

    static Coordinate[] shiftRing(Coordinate[] closed, int shift) {
        int n = closed.length - 1;
        Coordinate[] out = new Coordinate[n + 1];
        for (int i = 0; i < n; i++) {
            out[i] = closed[Math.floorMod(i + shift, n)].copy();
        }
        out[n] = out[0].copy();
        return out;
    }

    /** Moved so that its envelope's lower left corner is at the origin (exact for nearby coordinates). */
    public static Polygon toOrigin(Polygon p) {
        double x0 = Math.floor(p.getEnvelopeInternal().getMinX());
        double y0 = Math.floor(p.getEnvelopeInternal().getMinY());
        return transform(p, AffineTransformation.translationInstance(-x0, -y0));
    }

    public static Polygon transform(Geometry p, AffineTransformation t) {
        return (Polygon) t.transform(p);
    }

    /**
     * Random simple polygons: star-shaped about the origin, 4-12 vertices at jittered even angles (every angular
     * gap below π) and radii in [0.3, 3].
     */
    public static Arbitrary<Polygon> starPolygons() {
        return Arbitraries.integers().between(4, 12).flatMap(n -> Combinators.combine(
                Arbitraries.doubles().between(0, 0.5).list().ofSize(n),
                Arbitraries.doubles().between(0.3, 3).list().ofSize(n)).as((jitter, radii) -> {
                    Coordinate[] c = new Coordinate[n + 1];
                    for (int k = 0; k < n; k++) {
                        double t = 2 * Math.PI * (k + jitter.get(k)) / n;
                        c[k] = new Coordinate(radii.get(k) * Math.cos(t), radii.get(k) * Math.sin(t));
                    }
                    c[n] = c[0].copy();
                    return FACTORY.createPolygon(c);
                })).filter(Polygon::isValid);
    }
}
