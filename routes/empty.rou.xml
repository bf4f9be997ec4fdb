<?xml version="1.0" encoding="UTF-8"?>
<!-- No background demand (a foreign network run with no route files). -->
<routes xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/routes_file.xsd">
</routes>
