package org.tafbm.geotools.internal;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.util.concurrent.atomic.AtomicInteger;
import org.junit.jupiter.api.Test;

class BoundedCacheTest {
    @Test
    void holdsAtMostItsCapacityAndDropsAnEntryNotUsedSinceItWasStored() {
        BoundedCache<Integer, String> c = new BoundedCache<>(16);
        assertThat(c.capacity()).isEqualTo(16);
        for (int i = 0; i < 16; i++) {
            c.get(i, String::valueOf);
        }
        assertThat(c.size()).isEqualTo(16);
        c.get(0, k -> "reloaded"); // a use of 0: the clock passes over it once
        c.get(100, String::valueOf);
        assertThat(c.size()).isEqualTo(16);
        AtomicInteger loads = new AtomicInteger();
        assertThat(c.get(0, k -> "x" + loads.incrementAndGet())).isEqualTo("0");
        assertThat(c.get(100, k -> "x" + loads.incrementAndGet())).isEqualTo("100");
        assertThat(loads).hasValue(0);
        // exactly one of the 15 unused ones made room for 100
        int dropped = 0;
        for (int i = 1; i < 16; i++) {
            if (c.getIfPresent(i) == null) {
                dropped++;
            }
        }
        assertThat(dropped).isEqualTo(1);
    }

    @Test
    void anEntryInUseSurvivesAStreamOfNewKeys() {
        // the clock rule: a key used between insertions outlives 100 times the capacity of one-off keys
        BoundedCache<Integer, Integer> c = new BoundedCache<>(64);
        c.get(-1, k -> k);
        AtomicInteger loads = new AtomicInteger();
        for (int i = 0; i < 6_400; i++) {
            c.get(i, k -> k);
            assertThat(c.get(-1, k -> loads.incrementAndGet())).isEqualTo(-1);
        }
        assertThat(loads).hasValue(0);
        assertThat(c.size()).isEqualTo(64);
    }

    @Test
    void threadsStoringAndReadingAtOnceStayBoundedAndNeverSeeAnotherKeysValue() throws InterruptedException {
        BoundedCache<Integer, String> c = new BoundedCache<>(100);
        AtomicInteger wrong = new AtomicInteger();
        Thread[] threads = new Thread[4];
        for (int t = 0; t < threads.length; t++) {
            int seed = t;
            threads[t] = new Thread(() -> {
                for (int i = 0; i < 50_000; i++) {
                    int k = (i * 7 + seed * 13) % 400;
                    if (!c.get(k, String::valueOf).equals(String.valueOf(k))) {
                        wrong.incrementAndGet();
                    }
                }
            });
            threads[t].start();
        }
        for (Thread t : threads) {
            t.join();
        }
        assertThat(wrong).hasValue(0);
        assertThat(c.size()).isLessThanOrEqualTo(100);
    }

    @Test
    void largeCachesAreShardedButStillBounded() {
        BoundedCache<Integer, Integer> c = new BoundedCache<>(10_000);
        assertThat(c.capacity()).isEqualTo(10_000);
        for (int i = 0; i < 50_000; i++) {
            c.get(i, k -> k);
        }
        assertThat(c.size()).isLessThanOrEqualTo(c.capacity());
        c.clear();
        assertThat(c.size()).isZero();
    }

    @Test
    void keysWhoseHashesShareTheLowBitsStillUseTheWholeCapacity() {
        // keys whose hashes share their low bits (0, 16, 32, ... < 2^16): the spread hash lands them apart
        BoundedCache<Integer, Integer> c = new BoundedCache<>(10_000);
        for (int i = 0; i < 4_096; i++) {
            c.get(i * 16, k -> k);
        }
        assertThat(c.size()).isEqualTo(4_096);
        AtomicInteger loads = new AtomicInteger();
        for (int i = 0; i < 4_096; i++) {
            assertThat(c.get(i * 16, k -> -loads.incrementAndGet())).isEqualTo(i * 16);
        }
        assertThat(loads).hasValue(0);
    }

    @Test
    void putIfAbsentTellsWhetherItStored() {
        BoundedCache<String, Boolean> c = new BoundedCache<>(4);
        assertThat(c.putIfAbsent("a", true)).isTrue();
        assertThat(c.putIfAbsent("a", true)).isFalse();
    }

    @Test
    void badCapacity() {
        assertThatThrownBy(() -> new BoundedCache<>(0)).isInstanceOf(IllegalArgumentException.class)
                .hasMessage("Cache capacity must be at least 1, not 0");
    }
}
