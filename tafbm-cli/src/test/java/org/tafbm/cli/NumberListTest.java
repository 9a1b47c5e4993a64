package org.tafbm.cli;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import org.junit.jupiter.api.Test;

class NumberListTest {
    @Test
    void aCommaListIsItsValues() {
        assertThat(NumberList.parse("0,0.05,1", false).values()).containsExactly(0, 0.05, 1);
    }

    @Test
    void aRangeIsComputedInDecimal_endIncludedWhenReached() {
        assertThat(NumberList.parse("0:0.1:1", false).values())
                .containsExactly(0, 0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 1);
        assertThat(NumberList.parse("0:0.05:1", false).size()).isEqualTo(21);
        assertThat(NumberList.parse("1:-0.5:0", false).values()).containsExactly(1, 0.5, 0);
        assertThat(NumberList.parse("0:0.3:1", false).values()).containsExactly(0, 0.3, 0.6, 0.9);
        assertThat(NumberList.parse("0.5, 0:0.5:1", false).values()).containsExactly(0.5, 0, 0.5, 1);
    }

    @Test
    void scalesMayBeWrittenOneToN() {
        assertThat(NumberList.parse("1:30000,45000", true).values()).containsExactly(30000, 45000);
        assertThat(NumberList.parse("14000:4000:46000", true).size()).isEqualTo(9);
        assertThatThrownBy(() -> NumberList.parse("1:30000", false)).hasMessageContaining("'1:30000'");
    }

    @Test
    void badListsSayWhatIsWrong() {
        assertThatThrownBy(() -> NumberList.parse("0,,1", false)).hasMessageContaining("empty item");
        assertThatThrownBy(() -> NumberList.parse("0:0:1", false)).hasMessageContaining("step").hasMessageContaining("zero");
        assertThatThrownBy(() -> NumberList.parse("0:-1:1", false)).hasMessageContaining("away from its end");
        assertThatThrownBy(() -> NumberList.parse("0:1e-9:1", false)).hasMessageContaining("more than");
        assertThatThrownBy(() -> NumberList.parse("x", false)).hasMessageContaining("'x'");
        assertThatThrownBy(() -> new NumberList.GConverter().convert("0,1.5")).hasMessageContaining("[0, 1]");
    }
}
