/**
 * Pairing the features of a detailed layer with those of a generalized layer (by a shared attribute or by
 * largest overlap) and the local metric frame used to morph geographic data. Part of the application, not an
 * API: no stability promise.
 */
package org.tafbm.cli.match;
