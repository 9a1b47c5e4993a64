package org.tafbm.geotools.internal;

import java.util.Objects;
import java.util.concurrent.atomic.AtomicInteger;
import java.util.concurrent.atomic.AtomicIntegerArray;
import java.util.concurrent.atomic.AtomicReferenceArray;
import java.util.function.Function;

/**
 * A small bounded, thread-safe, lock-free cache: an open-addressing table of immutable entries (key, value, the
 * key's hash) in which a key lives within {@value #WINDOW} slots of its home slot, with at least twice as many
 * slots as the capacity. A lookup reads the window's hashes (one or two cache lines of a parallel int array) and
 * compares a key only where the hash matches, so a hit reads the entry, its key and its value and writes nothing
 * shared (no lock, no recency list): GeoServer renders many maps at once on one cache.
 *
 * <p>At most {@link #capacity()} entries are held. When the cache is full, or a key's window is, a new entry
 * replaces one of the window's by the clock rule (second chance): an entry used since the window was last swept
 * survives one sweep, so the recently used stay and the least recently used of a window go first; an
 * approximation of least-recently-used per window, not over the whole cache. Values are computed outside any
 * lock, so a slow computation never blocks other keys; two threads that miss the same key at once may both
 * compute and store it, and a lookup finds one of the two (values here are deterministic functions of their
 * key, so either is correct; the spare copy is evicted like any other entry). Keys and values must be immutable
 * or thread-safe. Not API.
 *
 * <p>Written for the plugin instead of using Caffeine so that the GeoServer plugin ships no third-party jar
 * that could clash with one already in {@code WEB-INF/lib}.
 */
public final class BoundedCache<K, V> {
    /** Slots a key may live in, from its home slot on. */
    private static final int WINDOW = 16;
    /** The largest capacity; larger ones are taken as this (2^24 plans would not fit a heap anyway). */
    private static final int MAX_CAPACITY = 1 << 24;

    private final AtomicReferenceArray<Entry<K, V>> slots;
    /** The hash of each slot's entry, a hint read before the entry (may lag a replacement: then a miss). */
    private final AtomicIntegerArray hashes;
    private final int mask;
    private final int capacity;
    private final AtomicInteger size = new AtomicInteger();
    /** Where the sweep for an entry to drop outside a key's window goes on (rare, see {@link #dropOne}). */
    private final AtomicInteger hand = new AtomicInteger();

    /**
     * @param capacity the most entries held, at least 1 (at most 2^24; more is taken as 2^24)
     * @throws IllegalArgumentException if capacity &lt; 1
     */
    public BoundedCache(int capacity) {
        if (capacity < 1) {
            throw new IllegalArgumentException("Cache capacity must be at least 1, not " + capacity);
        }
        this.capacity = Math.min(capacity, MAX_CAPACITY);
        // at least twice the capacity, a power of two: the table is never more than half full
        int n = Math.max(WINDOW, Integer.highestOneBit(this.capacity) << 2);
        this.slots = new AtomicReferenceArray<>(n);
        this.hashes = new AtomicIntegerArray(n);
        this.mask = n - 1;
    }

    /** The most entries this cache holds. */
    public int capacity() {
        return capacity;
    }

    /**
     * The value for the key, computed with {@code loader} on a miss and stored.
     *
     * @throws NullPointerException if key is null or the loader returns null
     */
    public V get(K key, Function<? super K, ? extends V> loader) {
        V v = getIfPresent(key);
        if (v != null) {
            return v;
        }
        V computed = Objects.requireNonNull(loader.apply(key), "cache loader returned null");
        if (putIfAbsent(key, computed)) {
            return computed;
        }
        V raced = getIfPresent(key); // another thread stored it first: the first value stored wins
        return raced != null ? raced : computed;
    }

    /** The value held for the key, or null; counts as a use of it. */
    public V getIfPresent(K key) {
        int h = spread(key.hashCode());
        int home = h & mask;
        for (int p = 0; p < WINDOW; p++) {
            int i = (home + p) & mask;
            if (hashes.get(i) == h) {
                Entry<K, V> e = slots.get(i);
                if (e != null && e.hash == h && key.equals(e.key)) {
                    if (!e.used) {
                        e.used = true; // a hint for the sweep; written once, not on every hit
                    }
                    return e.value;
                }
            }
        }
        return null;
    }

    /** Stores the value unless the key is present; true if it was absent (so this call stored it). */
    public boolean putIfAbsent(K key, V value) {
        Objects.requireNonNull(value, "value");
        Entry<K, V> entry = new Entry<>(key, value, spread(key.hashCode()));
        int home = entry.hash & mask;
        while (true) {
            int free = -1;
            for (int p = 0; p < WINDOW; p++) {
                int i = (home + p) & mask;
                Entry<K, V> e = slots.get(i);
                if (e == null) {
                    free = free < 0 ? i : free;
                } else if (e.hash == entry.hash && key.equals(e.key)) {
                    return false;
                }
            }
            if (free >= 0 && (reserve() || dropOne(home))) {
                if (slots.compareAndSet(free, null, entry)) {
                    hashes.set(free, entry.hash);
                    return true;
                }
                size.decrementAndGet(); // another thread took the slot: look again
                continue;
            }
            int victim = victim(home);
            if (victim >= 0) {
                Entry<K, V> old = slots.get(victim);
                if (old != null && slots.compareAndSet(victim, old, entry)) {
                    hashes.set(victim, entry.hash);
                    return true;
                }
            }
        }
    }

    /** Counts one more entry if the cache is not full. */
    private boolean reserve() {
        while (true) {
            int s = size.get();
            if (s >= capacity) {
                return false;
            }
            if (size.compareAndSet(s, s + 1)) {
                return true;
            }
        }
    }

    /**
     * The slot of the window to replace by the clock rule: the first entry not used since the last sweep,
     * clearing the use of those passed; if every one was used, the first. -1 if the window is empty.
     */
    private int victim(int home) {
        int first = -1;
        for (int p = 0; p < WINDOW; p++) {
            int i = (home + p) & mask;
            Entry<K, V> e = slots.get(i);
            if (e == null) {
                continue;
            }
            if (!e.used) {
                return i;
            }
            e.used = false;
            first = first < 0 ? i : first;
        }
        return first;
    }

    /**
     * The cache is full but the key's window has a free slot: drops an entry outside the window (the clock
     * rule, from where the last such sweep stopped) and keeps its count for the new one. Rare: the windows of
     * a table at most half full are seldom empty. True once an entry was dropped.
     */
    private boolean dropOne(int home) {
        for (int tries = 0; tries <= mask; tries++) {
            int i = hand.getAndIncrement() & mask;
            if (((i - home) & mask) < WINDOW) {
                continue; // the key's own window: its free slot is the one to fill
            }
            Entry<K, V> e = slots.get(i);
            if (e == null) {
                continue;
            }
            if (e.used) {
                e.used = false;
                continue;
            }
            if (slots.compareAndSet(i, e, null)) {
                return true; // its count now stands for the new entry
            }
        }
        return false;
    }

    /** The number of entries now held. */
    public int size() {
        return size.get();
    }

    /** Drops every entry. */
    public void clear() {
        for (int i = 0; i <= mask; i++) {
            if (slots.getAndSet(i, null) != null) {
                size.decrementAndGet();
            }
        }
    }

    /**
     * Every bit of the key's hash spread over the low ones, which pick the home slot (MurmurHash3's finalizer):
     * keys whose hashes differ only in high bits, or share their low bits, still land apart.
     */
    private static int spread(int h) {
        h = (h ^ (h >>> 16)) * 0x85EBCA6B;
        h = (h ^ (h >>> 13)) * 0xC2B2AE35;
        return h ^ (h >>> 16);
    }

    /** One cached key and value, and whether it was used since the last sweep of its window. */
    private static final class Entry<K, V> {
        final K key;
        final V value;
        final int hash;
        /** Set on a hit, cleared by a sweep; a plain field: a lost update only changes which entry goes. */
        boolean used;

        Entry(K key, V value, int hash) {
            this.key = key;
            this.value = value;
            this.hash = hash;
        }
    }
}
