package org.tafbm.geotools;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.IOException;
import java.util.ArrayList;
import java.util.List;
import java.util.logging.Logger;
import org.geotools.api.feature.simple.SimpleFeature;
import org.geotools.api.feature.simple.SimpleFeatureType;
import org.geotools.data.memory.MemoryDataStore;
import org.geotools.data.simple.SimpleFeatureCollection;
import org.geotools.data.simple.SimpleFeatureIterator;
import org.geotools.feature.simple.SimpleFeatureBuilder;
import org.junit.jupiter.api.Test;
import org.locationtech.jts.geom.Geometry;
import org.tafbm.geotools.internal.BoundedCache;
import org.tafbm.geotools.internal.FeatureMorpher;
import org.tafbm.geotools.internal.MorphSettings;
import org.tafbm.geotools.internal.OnceLog;
import org.tafbm.morph.TafbmMorpher;

/**
 * tafbm:Morph's output feature is the one SimpleFeatureBuilder makes from the input ({@code init}, {@code set}
 * of the default geometry, {@code buildFeature} with the input's id, the input's user data): the same class,
 * type, id, attribute values (the very objects, apart from the morphed geometry), user data, and the morph's
 * SRID and geometry user data. On the tiled NLS layer with user data on every 7th feature and an SRID and
 * geometry user data on every 11th a, plus a feature without geometries (drawn with none), and some features
 * of another type instance than the layer's schema (MorphingIterator hands those to the builder).
 */
class OutputFeatureTest {
    private static final String SCALE = "30000";

    @Test
    void eachOutputFeatureIsWhatTheFeatureBuilderMakesOfItsInput() throws IOException {
        SimpleFeatureType type = TiledLayer.type();
        MemoryDataStore store = new MemoryDataStore(type);
        List<SimpleFeature> input = new ArrayList<>();
        SimpleFeatureBuilder fb = new SimpleFeatureBuilder(type);
        try (SimpleFeatureIterator it = TiledLayer.layer(80, true).features()) {
            while (it.hasNext()) {
                SimpleFeature f = it.next();
                if (input.size() % 16 == 5) {
                    input.add(f); // of another (equal) type instance than the layer's schema: the builder's way
                    continue;
                }
                fb.init(f);
                SimpleFeature own = fb.buildFeature(f.getID());
                own.getUserData().putAll(f.getUserData());
                input.add(own);
            }
        }
        fb.set("nls_id", "none");
        SimpleFeature empty = fb.buildFeature(NlsLayer.TYPE + ".empty");
        empty.getUserData().put("note", "no geometries");
        input.add(empty);
        input.forEach(store::addFeature);
        SimpleFeatureCollection layer = NlsLayer.source(store).getFeatures();

        Logger logger = Logger.getLogger("test.output-feature." + System.nanoTime());
        MorphProcess process = new MorphProcess(TafbmMorpher::new, new BoundedCache<>(1000), new OnceLog(logger,
                1000));
        MorphSettings settings = MorphSettings.of(NlsLayer.B, null, SCALE, 10_000, 50_000, "linear", null, null);
        FeatureMorpher.Session reference = new FeatureMorpher(settings, type, TafbmMorpher::new,
                new BoundedCache<>(1000), new OnceLog(logger, 1000)).session();
        int withUserData = 0;
        int withGeometryUserData = 0;
        int compared = 0;
        int foreign = 0;
        for (int pass = 0; pass < 2; pass++) { // cold, then with the plans cached
            try (SimpleFeatureIterator in = layer.features();
                    SimpleFeatureIterator out = process.execute(layer, NlsLayer.B, null, SCALE, 10_000.0, 50_000.0,
                            "linear", null, null).features()) {
                while (in.hasNext()) {
                    SimpleFeature f = in.next();
                    SimpleFeature got = out.next();
                    SimpleFeature expected = built(f, layer.getSchema(), reference.morph(f));
                    foreign += f.getFeatureType() != layer.getSchema() ? 1 : 0;
                    assertThat(got.getClass()).isEqualTo(expected.getClass());
                    assertThat(got.getFeatureType()).isSameAs(expected.getFeatureType());
                    assertThat(got.getID()).isEqualTo(expected.getID());
                    assertThat(got.getUserData()).as(f.getID()).isEqualTo(expected.getUserData());
                    for (int i = 0; i < f.getAttributeCount(); i++) {
                        Object g = got.getAttribute(i);
                        Object e = expected.getAttribute(i);
                        if (e instanceof Geometry eg && i == 0) {
                            Geometry gg = (Geometry) g;
                            assertThat(gg.equalsExact(eg)).as(f.getID()).isTrue();
                            assertThat(gg.getClass()).isEqualTo(eg.getClass());
                            assertThat(gg.getSRID()).isEqualTo(eg.getSRID());
                            assertThat(gg.getUserData()).isEqualTo(eg.getUserData());
                            withGeometryUserData += eg.getUserData() != null ? 1 : 0;
                        } else {
                            assertThat(g).as("%s attribute %d", f.getID(), i).isSameAs(e);
                        }
                    }
                    withUserData += f.hasUserData() ? 1 : 0;
                    compared++;
                }
                assertThat(out.hasNext()).isFalse();
            }
        }
        assertThat(compared).isEqualTo(2 * 81);
        assertThat(foreign).isEqualTo(2 * 5); // features 5, 21, 37, 53, 69
        assertThat(withUserData).isEqualTo(2 * (12 + 1)); // features 0, 7, ..., 77 and the empty one
        assertThat(withGeometryUserData).isEqualTo(2 * 8); // features 0, 11, ..., 77
    }

    /** The output as SimpleFeatureBuilder makes it (what MorphingIterator did before it built features itself). */
    private static SimpleFeature built(SimpleFeature f, SimpleFeatureType schema, Geometry morphed) {
        SimpleFeatureBuilder b = new SimpleFeatureBuilder(schema);
        b.init(f);
        b.set(NlsLayer.A, morphed);
        SimpleFeature e = b.buildFeature(f.getID());
        if (f.hasUserData()) {
            e.getUserData().putAll(f.getUserData());
        }
        return e;
    }
}
