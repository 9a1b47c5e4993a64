package org.tafbm.geotools.internal;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.util.concurrent.atomic.AtomicInteger;
import org.junit.jupiter.api.Test;

class BoundedCacheTest {
    @Test
    void holdsAtMostItsCapacityAndDropsTheLeastRecentlyUsed() {
        BoundedCache<Integer, String> c = new BoundedCache<>(16);
        assertThat(c.capacity()).isEqualTo(16);
        for (int i = 0; i < 16; i++) {
            c.get(i, String::valueOf);
        }
        c.get(0, k -> "reloaded"); // touch 0: now 1 is the least recently used
        c.get(100, String::valueOf);
        assertThat(c.size()).isEqualTo(16);
        AtomicInteger loads = new AtomicInteger();
        assertThat(c.get(0, k -> "x" + loads.incrementAndGet())).isEqualTo("0");
        assertThat(c.get(1, k -> "x" + loads.incrementAndGet())).isEqualTo("x1");
        assertThat(loads).hasValue(1);
    }

    @Test
    void largeCachesAreShardedButStillBounded() {
        BoundedCache<Integer, Integer> c = new BoundedCache<>(10_000);
        assertThat(c.capacity()).isLessThanOrEqualTo(10_000).isGreaterThan(9_900);
        for (int i = 0; i < 50_000; i++) {
            c.get(i, k -> k);
        }
        assertThat(c.size()).isLessThanOrEqualTo(c.capacity());
        c.clear();
        assertThat(c.size()).isZero();
    }

    @Test
    void keysWhoseHashesShareTheLowBitsStillUseTheWholeCapacity() {
        // 16 shards of 625: keys that the low bits would all send to one shard (hashes 0, 16, 32, ... < 2^16)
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
