package org.tafbm.geotools;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import org.geotools.api.data.SimpleFeatureSource;
import org.geotools.api.feature.simple.SimpleFeature;
import org.geotools.api.filter.expression.Expression;
import org.geotools.filter.function.RenderingTransformation;
import org.geotools.geometry.jts.ReferencedEnvelope;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.Arguments;
import org.junit.jupiter.params.provider.MethodSource;
import org.locationtech.jts.geom.Geometry;
import org.tafbm.morph.MorphInputException;
import org.tafbm.morph.TafbmMorpher;
import org.tafbm.morph.TafbmOptions;
import org.tafbm.scale.ScaleMapping;
import org.geotools.filter.function.EnvFunction;

/**
 * The example SLD files shipped in tafbm-geotools/docs/sld, parsed as GeoTools' SLDParser parses a
 * {@code <Transformation>} and run as gt-render runs a rendering transformation (see {@link NlsLayer} for the
 * GeoTools 33.1 lines this mirrors), on all 574 bundled NLS Helsinki pairs at several scale denominators: the
 * output keeps every feature, id and attribute, and each default geometry equals what tafbm-core's
 * {@link TafbmMorpher} gives for that g. This is GeoTools' rendering path, not a running GeoServer.
 */
class SldRenderingPathTest {
    private static SimpleFeatureSource source;
    private static ReferencedEnvelope view;

    @BeforeAll
    static void layer() {
        source = NlsLayer.source(NlsLayer.store());
        view = NlsLayer.view(NlsLayer.extent(), source.getSchema().getCoordinateReferenceSystem());
    }

    @AfterEach
    void clearEnv() {
        EnvFunction.clearLocalValues();
    }

    static List<Arguments> cases() {
        List<Arguments> out = new ArrayList<>();
        ScaleMapping linear = ScaleMapping.linear(10_000, 50_000);
        ScaleMapping log = ScaleMapping.logarithmic(10_000, 50_000);
        // GeoServer passes the scale as a number; a numeric string must work too
        Object[] scales = {5_000, 10_000.0, "18000", 30_000, 46_000.0, 50_000, 120_000.0};
        for (Object s : scales) {
            out.add(Arguments.of("/sld/tafbm-morph-sld10.sld", linear, s));
            out.add(Arguments.of("/sld/tafbm-morph-se11.sld", log, s));
        }
        return out;
    }

    @ParameterizedTest(name = "{0} at 1:{2}")
    @MethodSource("cases")
    void outputEqualsCoreMorphAtG(String sld, ScaleMapping mapping, Object scale) {
        Expression tx = NlsLayer.transformation(sld);
        assertThat(tx).isInstanceOf(RenderingTransformation.class);
        double g = mapping.g(Double.parseDouble(scale.toString()));

        Map<String, SimpleFeature> out = NlsLayer.render(tx, source, view, scale);

        assertThat(out).hasSize(NlsLayer.pairs().size());
        int intermediate = 0;
        int coreRefused = 0;
        for (NlsLayer.Pair p : NlsLayer.pairs()) {
            SimpleFeature f = out.get(p.fid());
            assertThat(f).as(p.fid()).isNotNull();
            assertThat(f.getAttribute("nls_id")).isEqualTo(p.id());
            assertThat(f.getAttribute("iou")).isEqualTo(p.iou());
            assertThat(((Geometry) f.getAttribute(NlsLayer.B)).equalsExact(p.b())).isTrue();
            Geometry actual = (Geometry) f.getDefaultGeometry();
            assertThat(actual.isValid()).as(p.fid() + " valid").isTrue();
            Geometry expected;
            try {
                expected = new TafbmMorpher(TafbmOptions.defaults()).plan(p.a(), p.b()).at(g);
            } catch (MorphInputException e) {
                coreRefused++;
                expected = g >= 0.5 ? p.a() : p.b();
            }
            if (g == 1.0 || g == 0.0) {
                // the process draws a (b) itself there, which is what a plan gives at g = 1 (0)
                assertThat(actual.equalsExact(g == 1.0 ? p.a() : p.b())).as(p.fid()).isTrue();
                assertThat(actual.norm().equalsExact(expected.norm(), 1e-9)).as(p.fid() + " vs core at g=" + g)
                        .isTrue();
            } else {
                intermediate++;
                assertThat(actual.equalsExact(expected))
                        .as("%s at g=%s: %s vs core %s", p.fid(), g, actual, expected).isTrue();
            }
        }
        assertThat(coreRefused).as("pairs tafbm-core refused to plan").isZero();
        if (g > 0 && g < 1) {
            assertThat(intermediate).isEqualTo(NlsLayer.pairs().size());
            // not a or b: the morph really happened for most buildings
            long changed = NlsLayer.pairs().stream()
                    .filter(p -> {
                        Geometry geom = (Geometry) out.get(p.fid()).getDefaultGeometry();
                        return !geom.equalsExact(p.a()) && !geom.equalsExact(p.b());
                    }).count();
            assertThat(changed).isGreaterThan(NlsLayer.pairs().size() / 2);
        }
    }
}
