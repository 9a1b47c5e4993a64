package org.tafbm.metrics;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;
import static org.assertj.core.api.Assertions.within;
import static org.tafbm.metrics.TestPolygons.wkt;

import org.junit.jupiter.api.Test;
import org.locationtech.jts.geom.Polygon;
import org.tafbm.metrics.TestPolygons.NlsPair;

class SimilarityDegreeTest {

    @Test
    void normalizationIsDivisionByPiClamped() {
        assertThat(SimilarityDegree.normalize(0)).isEqualTo(0.0);
        assertThat(SimilarityDegree.normalize(Math.PI / 2)).isCloseTo(0.5, within(1e-15));
        assertThat(SimilarityDegree.normalize(7)).isEqualTo(1.0);
        assertThat(SimilarityDegree.fromDistance(Math.PI / 4)).isCloseTo(0.75, within(1e-15));
        assertThatThrownBy(() -> SimilarityDegree.normalize(-1)).isInstanceOf(IllegalArgumentException.class);
        assertThatThrownBy(() -> SimilarityDegree.normalize(Double.NaN)).isInstanceOf(IllegalArgumentException.class);
    }

    /** Square against 2:1 rectangle: TFD = π√5/12 (derived in TurningFunctionDistanceTest), degree 1 − √5/12. */
    @Test
    void squareAgainstRectangle() {
        Polygon square = wkt("POLYGON ((0 0, 1 0, 1 1, 0 1, 0 0))");
        Polygon rect = wkt("POLYGON ((0 0, 2 0, 2 1, 0 1, 0 0))");
        assertThat(SimilarityDegree.aDegree(square, rect)).isCloseTo(1 - Math.sqrt(5) / 12, within(1e-12));
        assertThat(SimilarityDegree.bDegree(rect, square)).isCloseTo(1 - Math.sqrt(5) / 12, within(1e-12));
        assertThat(SimilarityDegree.degree(square, square)).isEqualTo(1.0);
    }

    /** The spread of the degree between a and b on the real pairs, printed: where the normalization puts them. */
    @Test
    void nlsPairsSpread() {
        double min = 1;
        double max = 0;
        double sum = 0;
        double maxTfd = 0;
        for (NlsPair p : TestPolygons.nlsPairs()) {
            double tfd = TurningFunctionDistance.distance(p.a(), p.b());
            maxTfd = Math.max(maxTfd, tfd);
            double d = SimilarityDegree.fromDistance(tfd);
            min = Math.min(min, d);
            max = Math.max(max, d);
            sum += d;
        }
        int n = TestPolygons.nlsPairs().size();
        System.out.printf("similarity degree of a to b on %d NLS pairs: mean %.3f, min %.3f, max %.3f; "
                + "largest TFD %.3f rad%n", n, sum / n, min, max, maxTfd);
        assertThat(maxTfd).isLessThan(Math.PI); // no real pair is clamped
    }
}
