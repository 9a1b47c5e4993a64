package org.tafbm.bench.internal;

import java.util.ArrayList;
import java.util.List;
import org.locationtech.jts.geom.Envelope;
import org.locationtech.jts.geom.Geometry;
import org.locationtech.jts.geom.GeometryFactory;
import org.locationtech.jts.geom.MultiPolygon;
import org.locationtech.jts.geom.Polygon;
import org.locationtech.jts.geom.util.AffineTransformation;
import org.locationtech.jts.io.ParseException;
import org.locationtech.jts.io.WKTReader;
import org.tafbm.io.PairsCsv;

/**
 * The bundled NLS Helsinki 1:50k pairs (574 real pairs of a detailed footprint and its 1:50k generalization,
 * EPSG:3067 metres, see nls-helsinki/ATTRIBUTION.md inside the jar) and a scale series made from them.
 *
 * <p>{@link #tiled(int)} repeats the whole set as copies translated on a square grid whose cells are the set's
 * envelope plus a 100 m gap, so no two footprints of the series overlap and every copy keeps the real shapes
 * (TAFBM is translation invariant up to rounding). The series is deterministic: the same count gives the same
 * geometries in the same order (copy by copy, each copy in file order), as a renderer would meet them.
 */
public final class NlsPairs {
    /** Class-path location of the pairs file (the project's data/nls-helsinki/pairs-50k.csv). */
    public static final String RESOURCE = "/nls-helsinki/pairs-50k.csv";
    private static final double GAP = 100.0;

    /** One pair: a (detailed) and b (generalized), both polygons. */
    public record Pair(String id, Polygon detailed, Polygon generalized) {
    }

    private NlsPairs() {
    }

    /**
     * The bundled pairs in file order.
     *
     * @throws IllegalStateException naming the row when a WKT does not parse or is not one polygon
     */
    public static List<Pair> bundled() {
        GeometryFactory factory = new GeometryFactory();
        WKTReader reader = new WKTReader(factory);
        List<Pair> out = new ArrayList<>();
        for (PairsCsv.Row row : PairsCsv.readResource(NlsPairs.class, RESOURCE)) {
            out.add(new Pair(row.id(), polygon(reader, row.wktDetailed(), row, "wkt_detailed"),
                    polygon(reader, row.wktGeneralized(), row, "wkt_generalized")));
        }
        if (out.isEmpty()) {
            throw new IllegalStateException(RESOURCE + ": no pairs");
        }
        return out;
    }

    /**
     * The envelope of every pair's detailed and generalized footprint (a new envelope; the pairs are not changed).
     *
     * @param pairs the pairs, any number (none gives a null envelope)
     * @return their envelope
     */
    public static Envelope envelope(Iterable<Pair> pairs) {
        Envelope env = new Envelope();
        for (Pair p : pairs) {
            env.expandToInclude(p.detailed().getEnvelopeInternal());
            env.expandToInclude(p.generalized().getEnvelopeInternal());
        }
        return env;
    }

    /**
     * The first {@code count} pairs of the tiled series: copy 0 is the bundled set itself, copy k is the set
     * translated to grid cell k.
     *
     * @throws IllegalArgumentException if count is not positive
     */
    public static Pair[] tiled(int count) {
        if (count <= 0) {
            throw new IllegalArgumentException("count must be positive, not " + count);
        }
        List<Pair> base = bundled();
        Envelope env = envelope(base);
        int copies = (count + base.size() - 1) / base.size();
        int columns = (int) Math.ceil(Math.sqrt(copies));
        double cellW = env.getWidth() + GAP;
        double cellH = env.getHeight() + GAP;
        Pair[] out = new Pair[count];
        for (int k = 0; k < count; k++) {
            int copy = k / base.size();
            Pair p = base.get(k % base.size());
            if (copy == 0) {
                out[k] = p;
                continue;
            }
            AffineTransformation t = AffineTransformation.translationInstance((copy % columns) * cellW,
                    (copy / columns) * cellH);
            // transform() works on a copy: the bundled geometries are not touched
            out[k] = new Pair(p.id() + "@" + copy, (Polygon) t.transform(p.detailed()),
                    (Polygon) t.transform(p.generalized()));
        }
        return out;
    }

    private static Polygon polygon(WKTReader reader, String wkt, PairsCsv.Row row, String column) {
        Geometry g;
        try {
            g = reader.read(wkt);
        } catch (ParseException e) {
            throw new IllegalStateException(RESOURCE + ": line " + row.line() + " (id " + row.id() + "), " + column
                    + ": " + e.getMessage(), e);
        }
        if (g instanceof MultiPolygon && g.getNumGeometries() == 1) {
            g = g.getGeometryN(0);
        }
        if (!(g instanceof Polygon)) {
            throw new IllegalStateException(RESOURCE + ": line " + row.line() + " (id " + row.id() + "), " + column
                    + ": expected one polygon, got " + g.getGeometryType());
        }
        return (Polygon) g;
    }
}
