<additional>
    <tlLogic id="A0" type="static" programID="paper4" offset="0">
        <phase duration="2" state="GGGGgrrrrrGGGGgrrrrr"/>
        <phase duration="3" state="yyyyyrrrrryyyyyrrrrr"/>
        <phase duration="55" state="rrrrrGGGGgrrrrrGGGGg"/>
        <phase duration="3" state="rrrrryyyyyrrrrryyyyy"/>
    </tlLogic>
</additional>
