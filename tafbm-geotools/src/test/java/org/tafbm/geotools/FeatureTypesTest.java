package org.tafbm.geotools;

import static org.assertj.core.api.Assertions.assertThat;

import org.geotools.api.feature.simple.SimpleFeatureType;
import org.geotools.feature.simple.SimpleFeatureBuilder;
import org.geotools.feature.simple.SimpleFeatureTypeBuilder;
import org.junit.jupiter.api.Test;
import org.locationtech.jts.geom.Geometry;
import org.locationtech.jts.geom.Polygon;
import org.tafbm.geotools.internal.BoundedCache;
import org.tafbm.geotools.internal.FeatureMorpher;
import org.tafbm.geotools.internal.MorphSettings;
import org.tafbm.geotools.internal.OnceLog;
import org.tafbm.morph.TafbmMorpher;

/**
 * A reader's session finds a and b once per feature type and reads them by position: features of another type
 * (attributes in another order, or without b) are read by their own type's positions, not the last one's.
 */
class FeatureTypesTest {
    @Test
    void aSessionReadsEachFeatureByItsOwnType() {
        NlsLayer.Pair p = NlsLayer.pairs().get(7);
        NlsLayer.Pair q = NlsLayer.pairs().get(8);
        SimpleFeatureType layer = NlsLayer.type(NlsLayer.epsg("EPSG:3067", false), Polygon.class, true);
        // the same attributes, b first and a last
        SimpleFeatureTypeBuilder tb = new SimpleFeatureTypeBuilder();
        tb.setName(NlsLayer.TYPE);
        tb.setCRS(layer.getCoordinateReferenceSystem());
        tb.add("nls_id", String.class);
        tb.add(NlsLayer.B, Polygon.class);
        tb.add("iou", Double.class);
        tb.add(NlsLayer.A, Polygon.class);
        tb.setDefaultGeometry(NlsLayer.A);
        SimpleFeatureType reordered = tb.buildFeatureType();
        SimpleFeatureType withoutB = NlsLayer.type(layer.getCoordinateReferenceSystem(), Polygon.class, false);

        try (LogCapture logs = new LogCapture("test.feature-types." + System.nanoTime())) {
            MorphSettings settings = MorphSettings.of(NlsLayer.B, null, "30000", 10_000, 50_000, "linear", null,
                    null);
            FeatureMorpher morpher = new FeatureMorpher(settings, layer, TafbmMorpher::new, new BoundedCache<>(16),
                    new OnceLog(logs.logger, 16));
            FeatureMorpher.Session session = morpher.session();
            Geometry pq = session.morph(NlsLayer.feature(layer, "f.1", p.a(), p.b(), p.id(), p.iou()));
            Geometry expected = new TafbmMorpher().plan(p.a(), p.b()).evaluate(settings.g()).geometry();
            assertThat(pq.equalsExact(expected)).isTrue();

            SimpleFeatureBuilder fb = new SimpleFeatureBuilder(reordered);
            fb.set(NlsLayer.A, q.a());
            fb.set(NlsLayer.B, q.b());
            fb.set("nls_id", q.id());
            Geometry other = session.morph(fb.buildFeature("f.2"));
            Geometry expectedQ = new TafbmMorpher().plan(q.a(), q.b()).evaluate(settings.g()).geometry();
            assertThat(other.equalsExact(expectedQ)).isTrue();

            // no b in this type: the documented fallback, a at g = 0.5, logged with the feature's id
            Geometry alone = session.morph(NlsLayer.feature(withoutB, "f.3", p.a(), null, p.id(), p.iou()));
            assertThat(alone).isSameAs(p.a());
            assertThat(logs.count("f.3")).isEqualTo(1);
            assertThat(logs.count("null-generalized")).isEqualTo(1);

            // and back to the layer's type
            Geometry again = session.morph(NlsLayer.feature(layer, "f.4", q.a(), q.b(), q.id(), q.iou()));
            assertThat(again.equalsExact(expectedQ)).isTrue();
        }
    }
}
