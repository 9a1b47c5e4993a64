package org.tafbm.testdata;

import java.util.ArrayList;
import java.util.Collections;
import java.util.List;
import org.locationtech.jts.geom.Geometry;
import org.locationtech.jts.geom.GeometryFactory;
import org.locationtech.jts.geom.Polygon;
import org.locationtech.jts.geom.PrecisionModel;
import org.locationtech.jts.io.ParseException;
import org.locationtech.jts.io.WKTReader;
import org.tafbm.io.PairsCsv;

/**
 * The bundled real pairs: NLS Finland detailed buildings and their 1:50k generalization (data/nls-helsinki, CC BY
 * 4.0, see its ATTRIBUTION.md), loaded once per JVM. Shared with the other modules' tests through the test-jar.
 */
public final class NlsPairs {
    /** One real pair. */
    public record Pair(String id, Polygon detailed, Polygon generalized) {
    }

    public static final String RESOURCE = "/nls-helsinki/pairs-50k.csv";
    /** EPSG:3067 in metres; the data carries millimetres. */
    public static final GeometryFactory FACTORY = new GeometryFactory(new PrecisionModel(), 3067);

    private static List<Pair> pairs;

    private NlsPairs() {
    }

    /** All 574 pairs, in file order. */
    public static synchronized List<Pair> all() {
        if (pairs == null) {
            WKTReader reader = new WKTReader(FACTORY);
            List<Pair> out = new ArrayList<>();
            for (PairsCsv.Row row : PairsCsv.readResource(NlsPairs.class, RESOURCE)) {
                out.add(new Pair(row.id(), polygon(reader, row.wktDetailed(), row), polygon(reader,
                        row.wktGeneralized(), row)));
            }
            pairs = Collections.unmodifiableList(out);
        }
        return pairs;
    }

    /** The pair with this id. */
    public static Pair byId(String id) {
        return all().stream().filter(p -> p.id().equals(id)).findFirst()
                .orElseThrow(() -> new IllegalArgumentException("no pair " + id));
    }

    private static Polygon polygon(WKTReader reader, String wkt, PairsCsv.Row row) {
        try {
            Geometry g = reader.read(wkt);
            return (Polygon) g;
        } catch (ParseException | ClassCastException e) {
            throw new IllegalStateException(RESOURCE + " line " + row.line() + ": " + e.getMessage(), e);
        }
    }
}
