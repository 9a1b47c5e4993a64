package org.tafbm.bench.internal;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.ValueSource;
import org.locationtech.jts.algorithm.Orientation;
import org.locationtech.jts.geom.Coordinate;
import org.locationtech.jts.geom.Envelope;
import org.locationtech.jts.geom.Polygon;

/** The benchmark data is what the benchmarks' javadoc says it is. */
class BenchDataTest {

    @Test
    void bundledPairsAreTheCsvRowsAsValidPolygons() {
        List<NlsPairs.Pair> pairs = NlsPairs.bundled();
        assertThat(pairs).hasSize(574);
        for (NlsPairs.Pair p : pairs) {
            assertThat(p.detailed().isValid()).as(p.id()).isTrue();
            assertThat(p.generalized().isValid()).as(p.id()).isTrue();
        }
    }

    @Test
    void tiledCopiesAreTranslatedAndDoNotOverlap() {
        List<NlsPairs.Pair> base = NlsPairs.bundled();
        int copies = 5;
        NlsPairs.Pair[] tiled = NlsPairs.tiled(base.size() * copies - 7);
        assertThat(tiled).hasSize(base.size() * copies - 7);
        Envelope[] env = new Envelope[copies];
        for (int k = 0; k < tiled.length; k++) {
            int copy = k / base.size();
            NlsPairs.Pair original = base.get(k % base.size());
            if (copy == 0) {
                assertThat(tiled[k].detailed().equalsExact(original.detailed())).isTrue();
                assertThat(tiled[k].generalized().equalsExact(original.generalized())).isTrue();
            } else {
                assertThat(tiled[k].detailed().equalsExact(original.detailed())).isFalse();
            }
            // the same shape moved by one offset: every vertex of a and b shifted alike
            Coordinate[] ca = tiled[k].detailed().getCoordinates();
            Coordinate[] oa = original.detailed().getCoordinates();
            Coordinate[] cb = tiled[k].generalized().getCoordinates();
            Coordinate[] ob = original.generalized().getCoordinates();
            double dx = ca[0].x - oa[0].x;
            double dy = ca[0].y - oa[0].y;
            for (int i = 0; i < ca.length; i++) {
                assertThat(ca[i].x - oa[i].x).isCloseTo(dx, org.assertj.core.data.Offset.offset(1e-6));
                assertThat(ca[i].y - oa[i].y).isCloseTo(dy, org.assertj.core.data.Offset.offset(1e-6));
            }
            for (int i = 0; i < cb.length; i++) {
                assertThat(cb[i].x - ob[i].x).isCloseTo(dx, org.assertj.core.data.Offset.offset(1e-6));
                assertThat(cb[i].y - ob[i].y).isCloseTo(dy, org.assertj.core.data.Offset.offset(1e-6));
            }
            if (env[copy] == null) {
                env[copy] = new Envelope();
            }
            env[copy].expandToInclude(tiled[k].detailed().getEnvelopeInternal());
            env[copy].expandToInclude(tiled[k].generalized().getEnvelopeInternal());
        }
        for (int i = 0; i < copies; i++) {
            for (int j = i + 1; j < copies; j++) {
                assertThat(env[i].intersects(env[j])).as("copies %d and %d", i, j).isFalse();
            }
        }
        assertThat(base.get(0).detailed().getCoordinates()[0].x)
                .as("the bundled geometries are not moved").isEqualTo(NlsPairs.bundled().get(0).detailed()
                        .getCoordinates()[0].x);
    }

    @Test
    void tiledRejectsNonPositiveCounts() {
        assertThatThrownBy(() -> NlsPairs.tiled(0)).isInstanceOf(IllegalArgumentException.class);
    }

    @ParameterizedTest
    @ValueSource(ints = {4, 6, 10, 12, 100, 1000, 10000})
    void crenellationHasExactlyTheVertexCountAndIsRectilinearAndValid(int vertices) {
        Polygon a = Crenellation.detailed(vertices);
        assertThat(a.getNumPoints() - 1).isEqualTo(vertices);
        assertThat(a.isValid()).isTrue();
        assertThat(Orientation.isCCW(a.getExteriorRing().getCoordinates())).isTrue();
        assertRectilinear(a);
        Polygon coarse = Crenellation.coarse(vertices);
        assertThat(coarse.isValid()).isTrue();
        assertRectilinear(coarse);
        // about a tenth: 4 vertices per merged tooth, one merged tooth per ten, plus the corners
        assertThat(coarse.getNumPoints() - 1).isLessThanOrEqualTo(vertices / 10 + 16);
        Polygon rect = Crenellation.rectangle(vertices);
        assertThat(rect.getNumPoints() - 1).isEqualTo(4);
        assertThat(rect.covers(a)).isTrue();
    }

    @Test
    void crenellationRejectsOddCounts() {
        assertThatThrownBy(() -> Crenellation.detailed(11)).isInstanceOf(IllegalArgumentException.class);
        assertThatThrownBy(() -> Crenellation.detailed(2)).isInstanceOf(IllegalArgumentException.class);
    }

    private static void assertRectilinear(Polygon p) {
        Coordinate[] c = p.getExteriorRing().getCoordinates();
        for (int i = 0; i + 1 < c.length; i++) {
            assertThat(c[i].x == c[i + 1].x || c[i].y == c[i + 1].y).as("side %d of %s", i, p).isTrue();
        }
    }
}
