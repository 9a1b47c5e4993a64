package org.tafbm.frame;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatNullPointerException;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import org.junit.jupiter.api.Test;
import org.locationtech.jts.geom.Coordinate;
import org.locationtech.jts.geom.Geometry;
import org.locationtech.jts.geom.Polygon;
import org.locationtech.jts.geom.util.AffineTransformation;
import org.tafbm.morph.LinearMorpher;
import org.tafbm.morph.MorphInputException;
import org.tafbm.morph.MorphPlan;
import org.tafbm.morph.MorphResult;
import org.tafbm.morph.TafbmMorpher;
import org.tafbm.morph.TafbmOptions;
import org.tafbm.testdata.NlsPairs;

/** The planar-magnitude decorator (moved from the CLI to the core so library callers get it too). */
class LocalOriginStrategyTest {
    private static final double[] GS = {0, 0.1, 0.25, 0.5, 0.75, 0.9, 1};

    @Test
    void ordinaryFootprintsGetTheWrappedStrategysOwnResults() {
        TafbmMorpher tafbm = new TafbmMorpher();
        LocalOriginStrategy safe = LocalOriginStrategy.of(tafbm);
        assertThat(safe.name()).isEqualTo("tafbm");
        assertThat(safe.scalable()).isTrue();
        for (String id : new String[] {"416819820", "417551080", "416821371"}) {
            NlsPairs.Pair p = NlsPairs.byId(id);
            MorphPlan inner = tafbm.plan(p.detailed(), p.generalized());
            MorphPlan outer = safe.plan(p.detailed(), p.generalized());
            for (double g : GS) {
                assertThat(outer.at(g).equalsExact(inner.at(g))).as(id + " at g = " + g).isTrue();
            }
        }
    }

    @Test
    void farOutPairIsTheMorphOfThePairAtItsOwnPlace_withExactEnds() {
        // NLS pair 417551080 (a courtyard that closes) moved by 1e12, where a double's grid is 1.2e-4
        NlsPairs.Pair p = NlsPairs.byId("417551080");
        double shift = 1e12;
        Polygon a = moved(p.detailed(), shift);
        Polygon b = moved(p.generalized(), shift);
        MorphPlan far = LocalOriginStrategy.of(new TafbmMorpher()).plan(a, b);
        MorphPlan near = new TafbmMorpher().plan(p.detailed(), p.generalized());
        assertThat(far.at(1).equalsExact(a)).isTrue();
        assertThat(far.at(0).norm().equalsExact(b.norm())).isTrue();
        for (double g : GS) {
            MorphResult r = far.evaluate(g);
            assertThat(r.isFallback()).as("g = " + g).isFalse();
            assertThat(r.geometry().isValid()).as("g = " + g).isTrue();
            // the morph of the pair where it is, moved: the same shape up to the far grid's rounding
            Geometry expected = moved(near.at(g), shift);
            assertThat(r.geometry().getNumPoints()).as("g = " + g).isEqualTo(expected.getNumPoints());
            assertThat(r.geometry().norm().equalsExact(expected.norm(), 1e-3)).as("g = " + g).isTrue();
        }
    }

    @Test
    void hugeFootprintsAreScaledWhenScalable_andRefusedWithAnAbsoluteRadius() {
        Geometry a = scaled(NlsPairs.byId("416819820").detailed(), 1e160);
        Geometry b = scaled(NlsPairs.byId("416819820").generalized(), 1e160);
        MorphPlan plan = LocalOriginStrategy.of(new LinearMorpher()).plan(a, b);
        assertThat(plan.at(1).equalsExact(a)).isTrue();
        assertThat(plan.at(0.5).isValid()).isTrue();
        TafbmMorpher absolute = new TafbmMorpher(TafbmOptions.defaults().withMatchRadius(5));
        assertThatThrownBy(() -> LocalOriginStrategy.of(absolute, false).plan(a, b))
                .isInstanceOfSatisfying(MorphInputException.class,
                        e -> assertThat(e.reason()).isEqualTo("too-large-detailed"));
        // without the decorator the core refuses the span too: the decorator is what makes it morph
        assertThatThrownBy(() -> new LinearMorpher().plan(a, b)).isInstanceOf(MorphInputException.class);
    }

    @Test
    void nullStrategyIsRefused_andBadInputReachesTheStrategysOwnError() {
        assertThatNullPointerException().isThrownBy(() -> LocalOriginStrategy.of(null));
        assertThatThrownBy(() -> LocalOriginStrategy.of(new TafbmMorpher()).plan(null, null))
                .isInstanceOf(MorphInputException.class);
    }

    private static Polygon moved(Polygon p, double d) {
        Polygon c = (Polygon) p.copy();
        c.apply((Coordinate q) -> {
            q.x += d;
            q.y += d;
        });
        c.geometryChanged();
        return c;
    }

    private static Geometry scaled(Polygon p, double s) {
        return AffineTransformation.scaleInstance(s, s).transform(p);
    }
}
