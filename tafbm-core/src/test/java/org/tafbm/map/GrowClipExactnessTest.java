package org.tafbm.map;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.ArrayList;
import java.util.List;
import java.util.Optional;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.locationtech.jts.geom.Geometry;
import org.locationtech.jts.operation.buffer.BufferOp;
import org.locationtech.jts.operation.buffer.BufferParameters;
import org.locationtech.jts.operation.overlayng.OverlayNG;
import org.locationtech.jts.operation.overlayng.OverlayNGRobust;
import org.locationtech.jts.operation.valid.IsValidOp;
import org.tafbm.testdata.NlsMap;

/**
 * GrowClipFeature's plan-time overlays change nothing: on every grow-and-clip feature of the bundled NLS map
 * (its 66 n:1 groups; no 1:1 pair falls back to grow and clip there), evaluate(g) is, to the bit, the formula
 * (B ∩ mitreBuffer(U, r(t))) ∪ (U ∩ mitreBuffer(B, s(t))) computed from scratch, at g = 0.05, …, 0.95 and at g
 * so close to 0 that t = 1 − g rounds to 1 (where a flat area curve gives another radius than inside (0, 1)),
 * though evaluate computes its overlays without OverlayNGRobust's noding validation (checked instead).
 */
class GrowClipExactnessTest {
    private static final double[] GS = gs();
    private static List<GrowClipFeature> features;

    private static double[] gs() {
        double[] out = new double[21];
        for (int k = 1; k < 20; k++) {
            out[k - 1] = k / 20.0;
        }
        out[19] = 1e-20;
        out[20] = 1 - 1e-12;
        return out;
    }

    @BeforeAll
    static void planTheMap() {
        MapPlan plan = new MapMorpher().plan(NlsMap.detailed(), NlsMap.generalized(),
                MapMatcher.byOverlap(NlsMap.detailed(), NlsMap.generalized()));
        features = new ArrayList<>();
        for (FeaturePlan f : plan.features()) {
            if (f instanceof GrowClipFeature gc) {
                features.add(gc);
            }
        }
    }

    @Test
    void planTimeOverlaysAreUsedWhereNothingIsLostOrGained() {
        assertThat(features).hasSize(66);
        // the groups whose block covers their members: nothing lost, one s for every g inside (0, 1)
        assertThat(features.stream().filter(f -> f.planTimeOverlays() > 0).count()).isEqualTo(4);
        assertThat(features.stream().mapToInt(GrowClipFeature::planTimeOverlays).sum()).isEqualTo(4);
        int otherRadius = 0;
        for (GrowClipFeature f : features) {
            if (f.planTimeOverlays() == 0) {
                continue;
            }
            Geometry shared = f.kept(f.closeRadius(0.5));
            for (int k = 1; k < 20; k++) {
                assertThat(f.kept(f.closeRadius(k / 20.0))).as(f.relation().detailedKey()).isSameAs(shared);
            }
            // t = 1 − 1e-20 rounds to 1, where a curve flat below 0 gives s = h(U, B), not 0: made anew
            if (f.closeRadius(1.0) != f.closeRadius(0.5)) {
                assertThat(f.kept(f.closeRadius(1.0))).isNotSameAs(shared);
                otherRadius++;
            }
        }
        assertThat(otherRadius).isEqualTo(2);
    }

    @Test
    void everyEvaluationIsTheFormulaFromScratch() {
        // the evaluations' intersections are fast ones checked against the plan (GrowClipFeature's class doc):
        // inside the sweep every check passes, so the robust overlay is not needed there; at the ends, where
        // noding fails, it is; either way the result is the robust formula's to the bit
        long interiorRetries = 0;
        int compared = 0;
        for (GrowClipFeature f : features) {
            for (double g : GS) {
                long before = GrowClipFeature.robustRetries();
                Optional<MorphedFeature> m = f.evaluate(g);
                if (g >= 0.05 && g <= 0.95) {
                    interiorRetries += GrowClipFeature.robustRetries() - before;
                }
                assertThat(m).isPresent();
                MorphedFeature expected = fromScratch(f, g);
                String what = f.relation().detailedKey() + " at g = " + g;
                assertThat(m.get().status()).as(what).isEqualTo(expected.status());
                assertThat(m.get().geometry().equalsExact(expected.geometry())).as(what).isTrue();
                assertThat(m.get().geometry().toText()).as(what).isEqualTo(expected.geometry().toText());
                compared++;
            }
        }
        assertThat(compared).isEqualTo(66 * GS.length);
        assertThat(interiorRetries).isZero();
    }

    /** The evaluation as it was before the plan-time overlays: two buffers and three overlays every time. */
    private static MorphedFeature fromScratch(GrowClipFeature f, double g) {
        BufferParameters mitre = new BufferParameters();
        mitre.setJoinStyle(BufferParameters.JOIN_MITRE);
        mitre.setMitreLimit(GrowClipFeature.MITRE_LIMIT);
        double t = 1 - g;
        Geometry grown = OverlayNGRobust.overlay(f.block(), BufferOp.bufferOp(f.union(), f.growRadius(t), mitre),
                OverlayNG.INTERSECTION);
        Geometry kept = OverlayNGRobust.overlay(f.union(), BufferOp.bufferOp(f.block(), f.closeRadius(t), mitre),
                OverlayNG.INTERSECTION);
        Geometry a = GrowClipFeature.polygonal(OverlayNGRobust.overlay(grown, kept, OverlayNG.UNION));
        if (a.isEmpty() || !IsValidOp.isValid(a)) {
            return new MorphedFeature(f.relation(), g, g >= 0.5 ? f.union() : f.block(),
                    "fallback:invalid-intermediate");
        }
        return new MorphedFeature(f.relation(), g, a, f.fallback().orElse("ok"));
    }
}
