package org.tafbm.scale;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;
import static org.assertj.core.api.Assertions.within;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;

class ScaleMappingTest {
    private final ScaleMapping linear = ScaleMapping.linear(10_000, 50_000);
    private final ScaleMapping log = ScaleMapping.logarithmic(10_000, 50_000);

    /** The paper's Table 2: g and 1:T_mid for T_a = 10,000 and T_b = 50,000 (eq. 14). */
    @ParameterizedTest
    @CsvSource({"0.1,46000", "0.2,42000", "0.3,38000", "0.4,34000", "0.5,30000", "0.6,26000", "0.7,22000",
        "0.8,18000", "0.9,14000"})
    void linearMappingReproducesTable2(double g, double scale) {
        assertThat(linear.g(scale)).isCloseTo(g, within(1e-12));
        assertThat(linear.scaleDenominator(g)).isCloseTo(scale, within(1e-6));
    }

    @Test
    void endsAndClamping() {
        assertThat(linear.g(10_000)).isEqualTo(1.0);
        assertThat(linear.g(50_000)).isEqualTo(0.0);
        assertThat(linear.g(500)).isEqualTo(1.0);
        assertThat(linear.g(1e9)).isEqualTo(0.0);
        assertThat(log.g(5_000)).isEqualTo(1.0);
        assertThat(log.g(60_000)).isEqualTo(0.0);
    }

    /** Each web-map zoom level halves the scale denominator: the log mapping moves g by the same step per level. */
    @Test
    void logMappingIsEvenPerZoomLevel() {
        double step1 = log.g(10_000) - log.g(20_000);
        double step2 = log.g(20_000) - log.g(40_000);
        assertThat(step1).isCloseTo(step2, within(1e-12));
        assertThat(step1).isCloseTo(Math.log(2) / Math.log(5), within(1e-12));
        assertThat(log.scaleDenominator(log.g(27_000))).isCloseTo(27_000, within(1e-6));
    }

    @Test
    void badScalesAreClearErrors() {
        assertThatThrownBy(() -> ScaleMapping.linear(50_000, 10_000)).isInstanceOf(IllegalArgumentException.class)
                .hasMessageContaining("must be smaller");
        assertThatThrownBy(() -> ScaleMapping.linear(10_000, 10_000)).isInstanceOf(IllegalArgumentException.class);
        assertThatThrownBy(() -> ScaleMapping.linear(0, 10_000)).isInstanceOf(IllegalArgumentException.class)
                .hasMessageContaining("T_a");
        assertThatThrownBy(() -> ScaleMapping.linear(Double.NaN, 10_000)).isInstanceOf(IllegalArgumentException.class);
        assertThatThrownBy(() -> linear.g(Double.NaN)).isInstanceOf(IllegalArgumentException.class)
                .hasMessageContaining("Scale denominator");
        assertThatThrownBy(() -> linear.g(-5)).isInstanceOf(IllegalArgumentException.class);
        assertThatThrownBy(() -> ScaleMapping.Kind.of("cubic")).isInstanceOf(IllegalArgumentException.class)
                .hasMessageContaining("'linear' or 'log'");
        assertThat(ScaleMapping.Kind.of(" LOG ")).isEqualTo(ScaleMapping.Kind.LOG);
    }
}
