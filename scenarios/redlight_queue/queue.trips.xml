<routes>
    <trip id="queue0" depart="0.00" from="left0A0" to="A0right0" departLane="1" departSpeed="max"/>
    <trip id="queue1" depart="0.00" from="left0A0" to="A0right0" departLane="2" departSpeed="max"/>
    <trip id="queue2" depart="1.00" from="left0A0" to="A0right0" departLane="1" departSpeed="max"/>
    <trip id="queue3" depart="1.00" from="left0A0" to="A0right0" departLane="2" departSpeed="max"/>
    <trip id="queue4" depart="2.00" from="left0A0" to="A0right0" departLane="1" departSpeed="max"/>
    <trip id="queue5" depart="2.00" from="left0A0" to="A0right0" departLane="2" departSpeed="max"/>
    <trip id="ego" depart="6.00" from="left0A0" to="A0right0" departLane="1" departSpeed="max"/>
</routes>
