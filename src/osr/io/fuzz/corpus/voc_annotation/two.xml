<annotation>
	<filename>a.jpg</filename>
	<size><width>320</width><height>240</height><depth>3</depth></size>
	<object><name>Plastic-bottle</name><pose>Unspecified</pose>
		<bndbox><xmin>20</xmin><xmax>295</xmax><ymin>87</ymin><ymax>157.0</ymax></bndbox>
	</object>
	<!-- a comment --><object><name><![CDATA[can]]></name>
		<bndbox><xmin>1</xmin><xmax>11</xmax><ymin>2</ymin><ymax>40</ymax></bndbox>
	</object>
</annotation>
