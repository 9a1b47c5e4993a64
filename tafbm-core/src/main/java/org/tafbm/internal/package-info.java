/** Implementation details of tafbm: not API, no stability promise. */
package org.tafbm.internal;
