package org.tafbm.geotools.internal;

import java.util.LinkedHashMap;
import java.util.Map;
import java.util.Objects;
import java.util.function.Function;

/**
 * A small bounded, thread-safe cache: a fixed number of shards, each a least-recently-used {@link LinkedHashMap}
 * guarded by its own lock. Values are computed outside the lock, so a slow computation never blocks other keys;
 * two threads that miss the same key at once may both compute it, and the first value stored wins (values here
 * are deterministic functions of their key, so either is correct).
 *
 * <p>At most {@link #capacity()} entries are held; the least recently used entry of a full shard is dropped.
 * Keys and values must be immutable or thread-safe. Not API.
 *
 * <p>Written for the plugin instead of using Caffeine so that the GeoServer plugin ships no third-party jar
 * that could clash with one already in {@code WEB-INF/lib}.
 */
public final class BoundedCache<K, V> {
    private static final int MAX_SHARDS = 16;

    private final Shard<K, V>[] shards;
    private final int shardShift;
    private final int capacity;

    /**
     * @param capacity the most entries held, at least 1
     * @throws IllegalArgumentException if capacity &lt; 1
     */
    @SuppressWarnings("unchecked")
    public BoundedCache(int capacity) {
        if (capacity < 1) {
            throw new IllegalArgumentException("Cache capacity must be at least 1, not " + capacity);
        }
        int n = Integer.highestOneBit(Math.max(1, Math.min(MAX_SHARDS, capacity / 64)));
        this.shards = new Shard[n];
        this.shardShift = Integer.SIZE - Integer.numberOfTrailingZeros(n);
        int per = capacity / n;
        for (int i = 0; i < n; i++) {
            shards[i] = new Shard<>(per);
        }
        this.capacity = per * n;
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
        Shard<K, V> shard = shard(key);
        synchronized (shard) {
            V v = shard.get(key);
            if (v != null) {
                return v;
            }
        }
        V computed = Objects.requireNonNull(loader.apply(key), "cache loader returned null");
        synchronized (shard) {
            V raced = shard.putIfAbsent(key, computed);
            return raced != null ? raced : computed;
        }
    }

    /** The value held for the key, or null; counts as a use of it. */
    public V getIfPresent(K key) {
        Shard<K, V> shard = shard(key);
        synchronized (shard) {
            return shard.get(key);
        }
    }

    /** Stores the value unless the key is present; true if it was absent (so this call stored it). */
    public boolean putIfAbsent(K key, V value) {
        Objects.requireNonNull(value, "value");
        Shard<K, V> shard = shard(key);
        synchronized (shard) {
            return shard.putIfAbsent(key, value) == null;
        }
    }

    /** The number of entries now held. */
    public int size() {
        int n = 0;
        for (Shard<K, V> s : shards) {
            synchronized (s) {
                n += s.size();
            }
        }
        return n;
    }

    /** Drops every entry. */
    public void clear() {
        for (Shard<K, V> s : shards) {
            synchronized (s) {
                s.clear();
            }
        }
    }

    /**
     * The shard from the high bits of the key's hash times the golden ratio. Not from its low bits: each shard's
     * map picks its bucket from those, so keys of one shard would share them and crowd a 16th of its buckets.
     */
    private Shard<K, V> shard(K key) {
        if (shards.length == 1) {
            return shards[0];
        }
        return shards[(key.hashCode() * 0x9E3779B9) >>> shardShift];
    }

    private static final class Shard<K, V> extends LinkedHashMap<K, V> {
        private static final long serialVersionUID = 1L;
        private final int max;

        Shard(int max) {
            super(16, 0.75f, true);
            this.max = max;
        }

        @Override
        protected boolean removeEldestEntry(Map.Entry<K, V> eldest) {
            return size() > max;
        }
    }
}
