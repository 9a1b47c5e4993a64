package org.tafbm.geotools;

import java.io.IOException;
import java.io.UncheckedIOException;
import java.util.List;
import org.geotools.api.feature.simple.SimpleFeature;
import org.geotools.api.feature.simple.SimpleFeatureType;
import org.geotools.data.memory.MemoryDataStore;
import org.geotools.data.simple.SimpleFeatureCollection;
import org.geotools.data.simple.SimpleFeatureIterator;
import org.geotools.feature.simple.SimpleFeatureBuilder;
import org.geotools.feature.simple.SimpleFeatureTypeBuilder;
import org.locationtech.jts.geom.Envelope;
import org.locationtech.jts.geom.Geometry;
import org.locationtech.jts.geom.Polygon;
import org.locationtech.jts.geom.util.AffineTransformation;

/**
 * Test fixture: the layer of {@code TransformationBenchmark} (tafbm-bench): the first n of the NLS pairs tiled
 * on a square grid (cells of the set's envelope plus a 100 m gap, copy k in cell k, the way the benchmark's
 * {@code NlsPairs.tiled} lays them out) in a MemoryDataStore in EPSG:3067 with {@code geom} (a, the default
 * geometry), {@code geom_50k} (b) and {@code nls_id}; feature ids {@code buildings.<i>}.
 */
final class TiledLayer {
    private static final double GAP = 100.0;

    private TiledLayer() {
    }

    /** The benchmark's feature type: geom, geom_50k, nls_id. */
    static SimpleFeatureType type() {
        SimpleFeatureTypeBuilder tb = new SimpleFeatureTypeBuilder();
        tb.setName(NlsLayer.TYPE);
        tb.setCRS(NlsLayer.epsg("EPSG:3067", false));
        tb.add(NlsLayer.A, Polygon.class);
        tb.add(NlsLayer.B, Polygon.class);
        tb.add("nls_id", String.class);
        tb.setDefaultGeometry(NlsLayer.A);
        return tb.buildFeatureType();
    }

    /**
     * n tiled pairs; with {@code decorated}, every 7th feature also carries feature user data, and every 11th a
     * an SRID and geometry user data, so that a check of the output sees them passed on.
     */
    static SimpleFeatureCollection layer(int n, boolean decorated) {
        List<NlsLayer.Pair> base = NlsLayer.pairs();
        Envelope env = NlsLayer.extent();
        int copies = (n + base.size() - 1) / base.size();
        int columns = (int) Math.ceil(Math.sqrt(copies));
        double cellW = env.getWidth() + GAP;
        double cellH = env.getHeight() + GAP;
        SimpleFeatureType type = type();
        MemoryDataStore store = new MemoryDataStore(type);
        SimpleFeatureBuilder fb = new SimpleFeatureBuilder(type);
        for (int i = 0; i < n; i++) {
            int copy = i / base.size();
            NlsLayer.Pair p = base.get(i % base.size());
            Geometry a = p.a();
            Geometry b = p.b();
            String id = p.id();
            if (copy > 0) {
                AffineTransformation t = AffineTransformation.translationInstance((copy % columns) * cellW,
                        (copy / columns) * cellH);
                a = t.transform(a);
                b = t.transform(b);
                id = id + "@" + copy;
            }
            if (decorated && i % 11 == 0) {
                a = a.copy();
                a.setSRID(3067);
                a.setUserData("a-of-" + id);
            }
            fb.set(NlsLayer.A, a);
            fb.set(NlsLayer.B, b);
            fb.set("nls_id", id);
            SimpleFeature f = fb.buildFeature(NlsLayer.TYPE + "." + i);
            if (decorated && i % 7 == 0) {
                f.getUserData().put("tile", copy);
                f.getUserData().put("row", i);
            }
            store.addFeature(f);
        }
        try {
            return store.getFeatureSource(NlsLayer.TYPE).getFeatures();
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
    }

    /** Reads every feature's default geometry; the total vertex count (as the benchmark's drain). */
    static long drain(SimpleFeatureCollection c) {
        long points = 0;
        try (SimpleFeatureIterator it = c.features()) {
            while (it.hasNext()) {
                Geometry g = (Geometry) it.next().getDefaultGeometry();
                points += g == null ? 0 : g.getNumPoints();
            }
        }
        return points;
    }
}
