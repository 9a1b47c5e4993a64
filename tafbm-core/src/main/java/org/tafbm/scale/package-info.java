/** From a map scale denominator to the morph parameter g (eq. 1, 2 and 14 of Li, Li &amp; Xie 2017). */
package org.tafbm.scale;
