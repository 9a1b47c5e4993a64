package org.tafbm.geotools;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.List;
import java.util.Map;
import org.geotools.api.data.Query;
import org.geotools.api.data.SimpleFeatureSource;
import org.geotools.api.feature.simple.SimpleFeature;
import org.geotools.api.filter.Filter;
import org.geotools.api.filter.expression.Expression;
import org.geotools.api.filter.expression.PropertyName;
import org.geotools.data.DataUtilities;
import org.geotools.filter.function.EnvFunction;
import org.geotools.filter.function.RenderingTransformation;
import org.geotools.filter.visitor.ExtractBoundsFilterVisitor;
import org.geotools.geometry.jts.JTS;
import org.geotools.geometry.jts.ReferencedEnvelope;
import org.geotools.util.factory.Hints;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.locationtech.jts.geom.Envelope;
import org.locationtech.jts.geom.Geometry;
import org.tafbm.geotools.internal.QueryInverter;
import org.tafbm.morph.TafbmMorpher;
import org.tafbm.scale.ScaleMapping;

/**
 * invertQuery, called by gt-render's RenderingTransformationHelper before it queries the layer: it must fetch the
 * generalized geometry too, and buildings whose generalized or morphed shape is in view even when their
 * detailed shape is not.
 */
class InvertQueryTest {
    private static SimpleFeatureSource source;
    private static Expression tx;
    private final MorphProcess process = new MorphProcess();

    @BeforeAll
    static void layer() {
        source = NlsLayer.source(NlsLayer.store());
        tx = NlsLayer.transformation("/sld/tafbm-morph-sld10.sld");
    }

    @AfterEach
    void clearEnv() {
        EnvFunction.clearLocalValues();
    }

    private static ReferencedEnvelope env(double x0, double x1, double y0, double y1) {
        return new ReferencedEnvelope(x0, x1, y0, y1, source.getSchema().getCoordinateReferenceSystem());
    }

    private static List<String> names(Query q) {
        return q.getProperties().stream().map(PropertyName::getPropertyName).toList();
    }

    @Test
    void addsTheGeometryAttributesToAQueryThatListsProperties() {
        Query target = NlsLayer.renderingQuery(env(388000, 389000, 6674000, 6675000));
        Query inverted = process.invertQuery("geom_50k", null, target, null);
        assertThat(names(inverted)).containsExactly("geom", "nls_id", "iou", "geom_50k");

        Query withDetailed = process.invertQuery("geom_50k", "geom", target, null);
        assertThat(names(withDetailed)).containsExactly("geom", "nls_id", "iou", "geom_50k");

        Query renamed = process.invertQuery("geom_50k", "geom_10k", target, null);
        assertThat(names(renamed)).containsExactly("geom", "nls_id", "iou", "geom_50k", "geom_10k");
    }

    @Test
    void leavesAQueryForAllPropertiesForAllProperties() {
        Query target = new Query(NlsLayer.TYPE, NlsLayer.FF.bbox(NlsLayer.FF.property("geom"),
                env(388000, 389000, 6674000, 6675000)));
        assertThat(target.retrieveAllProperties()).isTrue();
        assertThat(process.invertQuery("geom_50k", null, target, null).retrieveAllProperties()).isTrue();
    }

    @Test
    void widensEachBoxOnBothGeometriesAndLeavesTheGivenQueryAlone() {
        ReferencedEnvelope view = env(388000, 389000, 6674000, 6674500);
        Query target = NlsLayer.renderingQuery(view);
        Hints hints = new Hints(Hints.GEOMETRY_DISTANCE, 2.8);
        hints.put(Hints.GEOMETRY_SIMPLIFICATION, 2.8);
        hints.put(Hints.FEATURE_2D, Boolean.TRUE);
        target.setHints(hints);
        Filter before = target.getFilter();
        String beforeText = target.toString();

        Query inverted = process.invertQuery("geom_50k", null, target, null);

        // the margin is 5 % of the longer side (1000 m) on every side
        double m = QueryInverter.MARGIN_SHARE * 1000;
        Envelope bounds = (Envelope) inverted.getFilter().accept(ExtractBoundsFilterVisitor.BOUNDS_VISITOR, null);
        assertThat(bounds).isEqualTo(new Envelope(388000 - m, 389000 + m, 6674000 - m, 6674500 + m));
        assertThat(inverted.getFilter().toString()).contains("geom_50k").contains("[ geom bbox");
        // generalization would change the footprints the plans are made of
        assertThat(inverted.getHints()).doesNotContainKeys(Hints.GEOMETRY_DISTANCE, Hints.GEOMETRY_SIMPLIFICATION);
        assertThat(inverted.getHints()).containsEntry(Hints.FEATURE_2D, Boolean.TRUE);
        // the renderer's query is untouched
        assertThat(target.getFilter()).isSameAs(before);
        assertThat(target.toString()).isEqualTo(beforeText);
        assertThat(target.getHints()).containsKeys(Hints.GEOMETRY_DISTANCE, Hints.GEOMETRY_SIMPLIFICATION);
    }

    @Test
    void aQueryWithoutABoxKeepsItsFilter() {
        Query target = new Query(NlsLayer.TYPE, Filter.INCLUDE, List.of(NlsLayer.FF.property("geom")));
        Query inverted = process.invertQuery("geom_50k", null, target, null);
        assertThat(inverted.getFilter()).isEqualTo(Filter.INCLUDE);
        assertThat(names(inverted)).containsExactly("geom", "geom_50k");
    }

    /**
     * The real NLS building whose generalized footprint sticks out furthest beyond its detailed one, and a view
     * that ends 0.5 m before the detailed footprint: a plain bounding-box query drops the building; with
     * invertQuery it is fetched and drawn, at g = 0 as b (which is in view) and in between as the core's morph.
     */
    @Test
    void aBuildingWhoseGeneralizedShapeIsInViewIsKeptThoughItsDetailedShapeIsJustOutside() {
        NlsLayer.Pair best = null;
        int side = -1;
        double offset = 0;
        for (NlsLayer.Pair p : NlsLayer.pairs()) {
            Envelope a = p.a().getEnvelopeInternal();
            Envelope b = p.b().getEnvelopeInternal();
            double[] out = {a.getMinX() - b.getMinX(), b.getMaxX() - a.getMaxX(), a.getMinY() - b.getMinY(),
                b.getMaxY() - a.getMaxY()};
            for (int s = 0; s < 4; s++) {
                if (out[s] > offset) {
                    offset = out[s];
                    side = s;
                    best = p;
                }
            }
        }
        assertThat(offset).as("b sticks out of a by").isGreaterThan(5.0);
        Envelope a = best.a().getEnvelopeInternal();
        ReferencedEnvelope view = switch (side) {
            case 0 -> env(a.getMinX() - 400, a.getMinX() - 0.5, a.getMinY() - 200, a.getMaxY() + 200);
            case 1 -> env(a.getMaxX() + 0.5, a.getMaxX() + 400, a.getMinY() - 200, a.getMaxY() + 200);
            case 2 -> env(a.getMinX() - 200, a.getMaxX() + 200, a.getMinY() - 400, a.getMinY() - 0.5);
            default -> env(a.getMinX() - 200, a.getMaxX() + 200, a.getMaxY() + 0.5, a.getMaxY() + 400);
        };
        Geometry viewBox = JTS.toGeometry((Envelope) view);
        assertThat(best.a().intersects(viewBox)).isFalse();
        assertThat(best.b().intersects(viewBox)).isTrue();
        String fid = best.fid();

        // without invertQuery (what a transformation without it would get): the building is not fetched
        try {
            List<String> plain = DataUtilities.list(source.getFeatures(
                    DataUtilities.mixQueries(new Query(NlsLayer.TYPE), NlsLayer.renderingQuery(view), null)))
                    .stream().map(SimpleFeature::getID).toList();
            assertThat(plain).doesNotContain(fid);
        } catch (java.io.IOException e) {
            throw new java.io.UncheckedIOException(e);
        }

        // with it, at and beyond T_b: drawn as b, in view
        Map<String, SimpleFeature> atTb = NlsLayer.render(tx, source, view, 60_000);
        assertThat(atTb).containsKey(fid);
        Geometry drawn = (Geometry) atTb.get(fid).getDefaultGeometry();
        assertThat(drawn.equalsExact(best.b())).isTrue();
        assertThat(drawn.intersects(viewBox)).isTrue();

        // in between: fetched, drawn as the core's morph; near T_b the morph reaches into the view
        ScaleMapping mapping = ScaleMapping.linear(10_000, 50_000);
        int inView = 0;
        for (double scale : new double[] {46_000, 40_000, 30_000}) {
            Map<String, SimpleFeature> out = NlsLayer.render(tx, source, view, scale);
            assertThat(out).as("at 1:" + scale).containsKey(fid);
            Geometry expected = new TafbmMorpher().plan(best.a(), best.b()).at(mapping.g(scale));
            Geometry got = (Geometry) out.get(fid).getDefaultGeometry();
            assertThat(got.equalsExact(expected)).isTrue();
            if (got.intersects(viewBox)) {
                inView++;
            }
        }
        System.out.printf("%s: b sticks out of a by %.2f m; morph in view at %d of 3 intermediate scales%n", fid,
                offset, inView);
        assertThat(inView).as("scales at which the morph of " + fid + " is in view").isGreaterThan(0);
    }

    @Test
    void theSldTransformationInvertsTheQueryThroughGeoTools() {
        // RenderingProcessFunction.invertQuery evaluates the SLD parameters with no feature and calls ours
        ReferencedEnvelope view = env(388000, 389000, 6674000, 6674500);
        EnvFunction.setLocalValue("wms_scale_denominator", 30_000);
        Query inverted = ((RenderingTransformation) tx).invertQuery(NlsLayer.renderingQuery(view),
                NlsLayer.grid(view, 30_000));
        assertThat(names(inverted)).containsExactly("geom", "nls_id", "iou", "geom_50k");
        Envelope bounds = (Envelope) inverted.getFilter().accept(ExtractBoundsFilterVisitor.BOUNDS_VISITOR, null);
        assertThat(bounds.getWidth()).isEqualTo(1000 * (1 + 2 * QueryInverter.MARGIN_SHARE));
    }
}
